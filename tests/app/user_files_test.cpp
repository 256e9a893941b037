// Nothing lost, ever (docs/reliability.md "Run folders" and "Writes that
// cannot lie"): Tandem deletes only what it wrote, --force never touches a
// folder that is not its to take, a full disk is a failure that says so, and
// an interrupted render leaves the earlier video whole. The tandem
// executable, as a user runs it.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "test_support.h"

namespace tandem {
namespace {

const std::string kTandem = TANDEM_EXECUTABLE;

std::string Shipped(const std::string& name) { return (testing::SourceDir() / "scenarios" / name).string(); }

testing::CommandResult RunTandem(const std::string& scenario, const std::filesystem::path& out,
                                 const std::string& flags) {
  return testing::RunCommand(kTandem + " run " + Shipped(scenario) + " --quiet --no-render --out " + out.string() +
                             " " + flags);
}

// `tandem run` under a file size limit of `blocks` (RLIMIT_FSIZE, with
// SIGXFSZ ignored so that a write past it fails with EFBIG instead of
// killing): a full disk that every machine can make.
testing::CommandResult RunWithFileLimit(int blocks, const std::string& scenario, const std::filesystem::path& out) {
  return testing::RunCommand("trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; exec " + kTandem + " run " +
                             Shipped(scenario) + " --plant model --quiet --no-render --out " + out.string());
}

void Write(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

// The issue's own attack: a folder that holds a user's files and a file
// named summary.json is not an earlier run. Nothing of it is deleted.
TEST(UserFiles, AFolderWithAUsersFilesIsRefusedOrKept) {
  const auto dir = testing::FreshDir("user_files_thesis");
  Write(dir / "thesis.tex", "chapter 1");
  Write(dir / "src" / "main.c", "int main;");
  Write(dir / "summary.json", "{}");
  const auto refused = RunTandem("paper.yaml", dir, "--max-steps 5");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("thesis.tex"), std::string::npos) << "names the files: " << refused.output;
  EXPECT_EQ(testing::ReadFile(dir / "thesis.tex"), "chapter 1");
  EXPECT_EQ(testing::ReadFile(dir / "src" / "main.c"), "int main;");
  EXPECT_EQ(testing::ReadFile(dir / "summary.json"), "{}");
  EXPECT_FALSE(std::filesystem::exists(dir / ".tandem.lock")) << "a refused folder is left as it was found";

  const auto forced = RunTandem("paper.yaml", dir, "--max-steps 5 --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(testing::ReadFile(dir / "thesis.tex"), "chapter 1");
  EXPECT_EQ(testing::ReadFile(dir / "src" / "main.c"), "int main;");
  EXPECT_TRUE(std::filesystem::exists(dir / "steps.csv"));
  // The next run without --force is refused again: the user's files are still not Tandem's.
  EXPECT_EQ(RunTandem("paper.yaml", dir, "--max-steps 5").exit_code, 2);
}

// An earlier run is removed file by file from its marker's list: a file the
// user put into the folder afterwards is refused, not deleted; without it
// the folder is replaced; plots that render added go with the rest.
TEST(UserFiles, AnEarlierRunIsRemovedByItsListOnly) {
  const auto dir = testing::FreshDir("user_files_earlier");
  ASSERT_EQ(RunTandem("paper.yaml", dir, "--max-steps 8").exit_code, 0);
  ASSERT_EQ(testing::RunCommand(kTandem + " render " + dir.string()).exit_code, 0);
  ASSERT_TRUE(std::filesystem::exists(dir / "plots" / "fig3.png"));
  Write(dir / "plots" / "my_notes.txt", "keep me");
  const auto refused = RunTandem("paper.yaml", dir, "--max-steps 8 --method cacc-oracle");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("plots/my_notes.txt"), std::string::npos) << refused.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "packets.csv")) << "nothing removed before the refusal";

  std::filesystem::remove(dir / "plots" / "my_notes.txt");
  const auto replaced = RunTandem("paper.yaml", dir, "--max-steps 8 --method cacc-oracle");
  EXPECT_EQ(replaced.exit_code, 0) << replaced.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "packets.csv")) << "the earlier run's files are gone";
  EXPECT_FALSE(std::filesystem::exists(dir / "plots")) << "and the plots render added";
  const std::string marker = testing::ReadFile(dir / ".tandem-run");
  EXPECT_NE(marker.find("state finished"), std::string::npos) << marker;
  EXPECT_NE(marker.find("file steps.csv"), std::string::npos) << marker;
}

// A TraCI server writes fcd.xml into the run folder itself, before Tandem
// connects: the cleaning keeps an fcd.xml written since the earlier run
// finished, and removes the earlier run's own (a server that writes none
// must not leave it looking like this run's). No server listens on port 1.
TEST(UserFiles, ATraciRunKeepsOnlyAnFcdWrittenSinceTheEarlierRun) {
  const auto dir = testing::FreshDir("user_files_traci_fcd");
  const std::string traci = "--traci 1 --traci-connect-timeout 0.2";
  ASSERT_EQ(RunTandem("paper.yaml", dir, "--max-steps 4").exit_code, 0);
  ASSERT_TRUE(std::filesystem::exists(dir / "fcd.xml"));
  EXPECT_EQ(RunTandem("paper.yaml", dir, traci).exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "fcd.xml")) << "the earlier run's fcd.xml went";

  ASSERT_EQ(RunTandem("paper.yaml", dir, "--max-steps 4").exit_code, 0);
  Write(dir / "fcd.xml", "<fcd-export/>\n");  // a server that has just started
  std::filesystem::last_write_time(dir / "fcd.xml",
                                   std::filesystem::file_time_type::clock::now() + std::chrono::seconds(2));
  EXPECT_EQ(RunTandem("paper.yaml", dir, traci).exit_code, 1);
  EXPECT_EQ(testing::ReadFile(dir / "fcd.xml"), "<fcd-export/>\n") << "the server's fcd.xml stays";
}

// Each command has a default folder of its own under out/<name>/, and no
// command replaces a folder another command wrote without --force: a
// network run, a compare and a run side by side, then a run into the
// compare's folder. Run from a fresh folder, as a user would.
TEST(UserFiles, TwoCommandsNeverShareOrReplaceAFolder) {
  const auto dir = testing::FreshDir("user_files_two_commands");
  const std::string in_dir = "cd " + dir.string() + " && " + kTandem;
  const std::string scenario = Shipped("quickstart.yaml");
  ASSERT_EQ(testing::RunCommand(in_dir + " network " + scenario + " --quiet").exit_code, 0);
  ASSERT_EQ(testing::RunCommand(in_dir + " compare " + scenario + " --methods predicted,latest --quiet --no-render")
                .exit_code,
            0);
  const auto run = testing::RunCommand(in_dir + " run " + scenario + " --quiet --no-render");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const auto out = dir / "out" / "quickstart";
  for (const char* folder : {"network", "compare", "predicted"}) {
    EXPECT_TRUE(std::filesystem::exists(out / folder / "summary.json") ||
                std::filesystem::exists(out / folder / "comparison.json"))
        << folder;
  }
  EXPECT_NE(testing::ReadFile(out / "compare" / ".tandem-run").find("command compare"), std::string::npos);

  const auto into_compare = RunTandem("quickstart.yaml", out / "compare", "");
  EXPECT_EQ(into_compare.exit_code, 2) << into_compare.output;
  EXPECT_NE(into_compare.output.find("holds the outputs of `tandem compare`"), std::string::npos)
      << into_compare.output;
  EXPECT_TRUE(std::filesystem::exists(out / "compare" / "comparison.json")) << "nothing removed";
  const auto forced = RunTandem("quickstart.yaml", out / "compare", "--force");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_FALSE(std::filesystem::exists(out / "compare" / "comparison.json")) << "--force replaces them";
}

// --force never writes into /, $HOME, a repository root, the current folder
// or the folders above it, or a folder that holds the scenario; it says so
// before it creates anything there.
TEST(UserFiles, ForceRefusesFoldersThatAreNotTandemsToTake) {
  const auto root = testing::FreshDir("user_files_force");
  Write(root / "repo" / ".git" / "HEAD", "ref: refs/heads/main");
  Write(root / "repo" / "notes.md", "x");
  Write(root / "home" / "Documents" / "a.txt", "x");
  std::filesystem::copy_file(Shipped("paper.yaml"), root / "paper.yaml");
  const std::string scenario = Shipped("paper.yaml");
  struct Case {
    std::string command;
    std::string why;
  };
  const std::vector<Case> cases = {
      {kTandem + " run " + scenario + " --quiet --no-render --force --out " + (root / "repo").string(),
       "the root of a repository"},
      {"HOME=" + (root / "home").string() + " " + kTandem + " run " + scenario + " --quiet --no-render --force --out " +
           (root / "home").string(),
       "your home folder"},
      {"cd " + (root / "home" / "Documents").string() + " && " + kTandem + " run " + scenario +
           " --quiet --no-render --force --out ..",
       "the current folder"},
      {kTandem + " run " + scenario + " --quiet --no-render --force --out " +
           (testing::SourceDir() / "scenarios").string(),
       "paper.yaml"},
      {kTandem + " run " + scenario + " --quiet --no-render --force --out /", "root"},
  };
  for (const Case& c : cases) {
    const auto result = testing::RunCommand(c.command);
    EXPECT_EQ(result.exit_code, 2) << c.command << "\n" << result.output;
    EXPECT_NE(result.output.find(c.why), std::string::npos) << result.output;
  }
  EXPECT_FALSE(std::filesystem::exists("/.tandem.lock"));
  EXPECT_FALSE(std::filesystem::exists(root / "repo" / ".tandem.lock"));
  EXPECT_FALSE(std::filesystem::exists(root / "home" / "steps.csv"));
  EXPECT_FALSE(std::filesystem::exists(testing::SourceDir() / "scenarios" / "steps.csv"));
  EXPECT_EQ(testing::ReadFile(root / "repo" / "notes.md"), "x");
  EXPECT_EQ(testing::ReadFile(root / "home" / "Documents" / "a.txt"), "x");
}

// A full disk (RunWithFileLimit): the run stops with exit 1 and one message that names the file and the cause, and
// summary.json is whole and says completed: false.
TEST(UserFiles, AFullDiskStopsTheRunAndSaysWhichFileAndWhy) {
  const auto dir = testing::FreshDir("user_files_full");
  const auto result = RunWithFileLimit(40, "ring.yaml", dir);
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("cannot write " + (dir / "steps.csv").string() + ": File too large"), std::string::npos)
      << result.output;
  const auto summary = nlohmann::json::parse(testing::ReadFile(dir / "summary.json"));
  EXPECT_FALSE(summary.at("completed").get<bool>());
  EXPECT_NE(summary.at("failure").get<std::string>().find("File too large"), std::string::npos);
  EXPECT_LT(summary.at("steps").get<int>(), summary.at("steps_planned").get<int>());
}

// The same limit below summary.json's size: no summary at all, and the
// message says so instead of pointing to one.
TEST(UserFiles, ASummaryThatCannotBeWrittenIsAbsentAndTheMessageSaysSo) {
  const auto dir = testing::FreshDir("user_files_no_summary");
  const auto result = RunWithFileLimit(2, "paper.yaml", dir);
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("File too large"), std::string::npos) << result.output;
  if (!std::filesystem::exists(dir / "summary.json")) {
    EXPECT_NE(result.output.find("no summary.json"), std::string::npos) << result.output;
  } else {
    EXPECT_FALSE(nlohmann::json::parse(testing::ReadFile(dir / "summary.json")).at("completed").get<bool>());
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << "no temporary file left: " << entry.path();
  }
}

// SIGINT while render encodes the video: the complete earlier video stays
// as it was, byte for byte.
TEST(UserFiles, SigintDuringRenderKeepsTheEarlierVideo) {
  const auto dir = testing::FreshDir("user_files_render");
  ASSERT_EQ(testing::RunCommand(kTandem + " run " + Shipped("ring.yaml") +
                                " --plant model --max-steps 800 --quiet --out " + dir.string())
                .exit_code,
            0);
  const auto video = dir / "video" / "ring_predicted.mp4";
  ASSERT_TRUE(std::filesystem::exists(video));
  const std::string before = testing::ReadFile(video);
  const pid_t pid = fork();
  if (pid == 0) {
    execl(kTandem.c_str(), kTandem.c_str(), "render", dir.c_str(), nullptr);
    _exit(127);
  }
  const auto partial = dir / "video" / "ring_predicted.partial.mp4";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(partial) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(std::filesystem::exists(partial)) << "the render reached its video";
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) || WEXITSTATUS(status) != 0);
  EXPECT_EQ(testing::ReadFile(video), before);
  // The leftover is Tandem's by its name: the next run into the folder takes it away.
  const auto next = testing::RunCommand(kTandem + " run " + Shipped("ring.yaml") +
                                        " --plant model --quiet --no-render --max-steps 5 --out " + dir.string());
  EXPECT_EQ(next.exit_code, 0) << next.output;
  EXPECT_FALSE(std::filesystem::exists(partial));
}

}  // namespace
}  // namespace tandem
