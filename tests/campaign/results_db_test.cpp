#include "campaign/results_db.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace tandem::campaign {
namespace {

// A reader that opens the database while the campaign creates it (the test
// that polls its rows, a user's pandas): both switch the new file to WAL at
// once, and SQLite answers one of them "locked" without waiting. Neither may
// fail for it.
TEST(ResultsDb, ConnectionsOpeningANewFileTogetherAllOpen) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("tandem_test_results_db_race_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::atomic<int> failures{0};
  std::string first_failure;
  for (int round = 0; round < 40; ++round) {
    const auto file = dir / ("campaign_" + std::to_string(round) + ".sqlite");
    std::atomic<bool> go{false};
    std::vector<std::thread> openers;
    for (int i = 0; i < 4; ++i) {
      openers.emplace_back([&, i] {
        while (!go.load()) std::this_thread::yield();
        try {
          ResultsDb db(file);
          if (i == 0 && !db.HasTable("runs")) db.Execute("CREATE TABLE IF NOT EXISTS runs (id INTEGER)");
          db.Query("SELECT name FROM sqlite_master");
        } catch (const std::exception& error) {
          if (failures.fetch_add(1) == 0) first_failure = error.what();
        }
      });
    }
    go = true;
    for (std::thread& opener : openers) opener.join();
  }
  EXPECT_EQ(failures.load(), 0) << first_failure;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tandem::campaign
