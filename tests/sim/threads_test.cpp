// tandem run --threads: the vehicles of a step decide at once, and the
// outputs are byte-identical to deciding in turn (on the exact model, so
// that the test needs no SUMO: the controllers do not see the difference).
#include <gtest/gtest.h>

#include <unistd.h>

#include "scenario/scenario_loader.h"
#include "sim/platoon/dmpc_platoon.h"
#include "sim/run.h"
#include "test_support.h"

namespace tandem::sim {
namespace {

std::filesystem::path RunWith(const Scenario& scenario, int threads, const std::string& name) {
  RunOptions options;
  options.method = control::Method::kPredicted;
  options.plant = PlantKind::kModel;
  options.qp_backend = control::QpBackend::kDense;
  options.threads = threads;
  options.show_progress = false;
  options.force = true;
  options.out_dir =
      std::filesystem::temp_directory_path() / ("tandem_threads_" + name + "_" + std::to_string(getpid()));
  RunScenario(scenario, options);
  return options.out_dir;
}

TEST(Threads, ManyThreadsGiveTheSameOutputsAsOne) {
  // Eight vehicles, soft fallbacks and collisions: every path of a decision.
  const Scenario scenario = LoadScenario(std::filesystem::path(TANDEM_SOURCE_DIR) / "scenarios" / "hard_braking.yaml");
  const auto one = RunWith(scenario, 1, "one");
  const auto three = RunWith(scenario, 3, "three");
  for (const char* file : {"steps.csv", "packets.csv", "hops.csv", "scenario.resolved.yaml"}) {
    const std::string a = testing::ReadFile(one / file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, testing::ReadFile(three / file)) << file;
  }
  std::filesystem::remove_all(one);
  std::filesystem::remove_all(three);
}

TEST(Threads, OnlyAThreadSafeSolverAndAnOrderFreeMethodDecideAtOnce) {
  const Scenario scenario = LoadScenario(std::filesystem::path(TANDEM_SOURCE_DIR) / "scenarios" / "paper.yaml");
  const std::vector<Member> members = PlatoonMembers(scenario);
  DmpcPlatoon dense(scenario, members, control::Method::kPredicted, control::QpBackend::kDense);
  EXPECT_EQ(dense.SetThreads(3), 3);
  DmpcPlatoon clp(scenario, members, control::Method::kPredicted, control::QpBackend::kClp);
  EXPECT_EQ(clp.SetThreads(3), 1) << "Clp is not relied on across threads";
  DmpcPlatoon zero_delay(scenario, members, control::Method::kZeroDelay, control::QpBackend::kDense);
  EXPECT_EQ(zero_delay.SetThreads(3), 1) << "a zero-delay follower waits for its predecessor's decision";
}

}  // namespace
}  // namespace tandem::sim
