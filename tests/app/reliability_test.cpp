// Faults at run time (docs/reliability.md, findings 1, 2, 3, 6, 7 and 10):
// the tandem executable, as a user runs it.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "test_support.h"

namespace tandem {
namespace {

const std::string kTandem = TANDEM_EXECUTABLE;

std::string Shipped(const std::string& name) { return (testing::SourceDir() / "scenarios" / name).string(); }

// A copy of a shipped scenario in `dir`, with one text replaced and the
// network path made absolute.
std::filesystem::path Variant(const std::filesystem::path& dir, const std::string& name, const std::string& from,
                              const std::string& to) {
  std::string text = testing::ReadFile(Shipped(name));
  text.replace(text.find("../sumo_networks"), 16, (testing::SourceDir() / "sumo_networks").string());
  if (!from.empty()) text.replace(text.find(from), from.size(), to);
  const auto file = dir / ("variant_" + name);
  std::ofstream(file) << text;
  return file;
}

nlohmann::json Summary(const std::filesystem::path& dir) {
  return nlohmann::json::parse(testing::ReadFile(dir / "summary.json"));
}

// Starts tandem in the background, its output into `log`; returns its pid.
pid_t Start(const std::string& arguments, const std::filesystem::path& log = "/dev/null") {
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + kTandem + " " + arguments + " > " + log.string() + " 2>&1").c_str(),
          nullptr);
    _exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// Waits until steps.csv holds `bytes` (or 30 s pass).
void WaitForRows(const std::filesystem::path& steps_csv, std::uintmax_t bytes) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  auto size = [&] {
    std::error_code missing;
    const std::uintmax_t n = std::filesystem::file_size(steps_csv, missing);
    return missing ? 0 : n;
  };
  while (std::chrono::steady_clock::now() < deadline && size() < bytes) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// Finding 1: SUMO aborts on a network with a negative lane length. The check
// refuses it first; forced past the check, the abort kills the simulation
// process, and the run still ends with a summary and exit 1.
TEST(Reliability, AnAbortInsideSumoStillLeavesASummary) {
  const auto dir = testing::FreshDir("rel_abort");
  std::string net = testing::ReadFile(testing::SourceDir() / "sumo_networks/highway/highway.net.xml");
  net.replace(net.find("length=\"20000.00\""), 17, "length=\"-5.00\"");
  std::ofstream(dir / "negative.net.xml") << net;
  const auto scenario =
      Variant(dir, "quickstart.yaml", (testing::SourceDir() / "sumo_networks/highway/highway.net.xml").string(),
              (dir / "negative.net.xml").string());
  const auto checked = testing::RunCommand(kTandem + " validate " + scenario.string());
  EXPECT_EQ(checked.exit_code, 2) << checked.output;
  EXPECT_NE(checked.output.find("has length '-5.00'; expected a number > 0"), std::string::npos) << checked.output;

  const auto out = dir / "out";
  const auto result = testing::RunCommand(kTandem + " run " + scenario.string() +
                                          " --no-network-check --quiet --no-render --out " + out.string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("died by SIGABRT"), std::string::npos) << result.output;
  const auto summary = Summary(out);
  EXPECT_FALSE(summary.at("completed").get<bool>());
  EXPECT_NE(summary.at("failure").get<std::string>().find("SIGABRT"), std::string::npos);
  // The crashed run's files are listed as Tandem's: the next run replaces them without --force.
  const auto next = testing::RunCommand(kTandem + " run " + Shipped("paper.yaml") +
                                        " --plant model --max-steps 3 --quiet --no-render --out " + out.string());
  EXPECT_EQ(next.exit_code, 0) << next.output;
}

// Finding 2: SIGINT and SIGTERM finish the step, close SUMO and write the
// summary; exit 128 + the signal; render draws the interrupted run.
TEST(Reliability, SignalsEndARunWithAWholeSummary) {
  for (const int signal : {SIGINT, SIGTERM}) {
    const auto out = testing::FreshDir("rel_signal_" + std::to_string(signal));
    const std::filesystem::path log = out.string() + ".log";
    const pid_t pid = Start("run " + Shipped("ring.yaml") + " --quiet --no-render --out " + out.string(), log);
    WaitForRows(out / "steps.csv", 20000);
    std::error_code missing;
    const auto size_at_kill = std::filesystem::file_size(out / "steps.csv", missing);
    kill(pid, signal);
    EXPECT_EQ(Wait(pid), 128 + signal) << "steps.csv held " << size_at_kill
                                       << " bytes at the signal; tandem said: " << testing::ReadFile(log);
    const auto summary = Summary(out);
    EXPECT_FALSE(summary.at("completed").get<bool>());
    EXPECT_NE(summary.at("failure").get<std::string>().find(signal == SIGINT ? "SIGINT" : "SIGTERM"),
              std::string::npos);
    const std::string fcd = testing::ReadFile(out / "fcd.xml");
    EXPECT_NE(fcd.find("</fcd-export>"), std::string::npos) << "fcd.xml is well-formed";
    const auto rows = testing::ReadCsv(out / "steps.csv");
    EXPECT_EQ(rows.size(), summary.at("steps").get<std::size_t>() * 5);
    const auto render = testing::RunCommand(kTandem + " render " + out.string());
    EXPECT_EQ(render.exit_code, 0) << render.output;
  }
}

// Finding 3: a second run into a folder in use fails at once; a later run
// replaces an earlier one whole; a folder Tandem did not write is refused.
TEST(Reliability, RunFoldersNeverMix) {
  const auto out = testing::FreshDir("rel_folder");
  const pid_t pid = Start("run " + Shipped("ring.yaml") + " --quiet --no-render --out " + out.string());
  WaitForRows(out / "steps.csv", 5000);
  const auto second =
      testing::RunCommand(kTandem + " run " + Shipped("paper.yaml") + " --quiet --no-render --out " + out.string());
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find("another tandem run is writing into this folder"), std::string::npos) << second.output;
  kill(pid, SIGTERM);
  Wait(pid);

  const auto again = testing::RunCommand(kTandem + " run " + Shipped("paper.yaml") +
                                         " --method cacc-oracle --quiet --no-render --out " + out.string());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_FALSE(std::filesystem::exists(out / "packets.csv")) << "the earlier predicted run's files are gone";
  EXPECT_EQ(testing::ReadCsv(out / "steps.csv").size(), 60u * 3);
  EXPECT_EQ(Summary(out).at("method"), "cacc-oracle");

  const auto foreign = testing::FreshDir("rel_foreign");
  std::ofstream(foreign / "thesis.tex") << "mine";
  const auto refused =
      testing::RunCommand(kTandem + " run " + Shipped("paper.yaml") + " --quiet --no-render --out " + foreign.string());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_TRUE(std::filesystem::exists(foreign / "thesis.tex"));
  const auto forced = testing::RunCommand(kTandem + " run " + Shipped("paper.yaml") +
                                          " --force --quiet --no-render --out " + foreign.string());
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(testing::ReadFile(foreign / "thesis.tex"), "mine") << "--force writes beside a user's file, never over it";
}

// Finding 6: bad --out and a folder as the scenario are input errors.
TEST(Reliability, BadOutputFoldersAndScenarioPathsAreInputErrors) {
  const auto dir = testing::FreshDir("rel_out");
  std::ofstream(dir / "a_file") << "x";
  for (const auto& out : {dir / "a_file", dir / "a_file" / "below", std::filesystem::path("/proc/no/such")}) {
    const auto result =
        testing::RunCommand(kTandem + " run " + Shipped("paper.yaml") + " --quiet --no-render --out " + out.string());
    EXPECT_EQ(result.exit_code, 2) << out << "\n" << result.output;
    EXPECT_NE(result.output.find("--out " + out.string()), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("summary.json"), std::string::npos) << "no summary is promised: " << result.output;
  }
  const auto folder = testing::RunCommand(kTandem + " validate " + dir.string());
  EXPECT_EQ(folder.exit_code, 2) << folder.output;
  EXPECT_NE(folder.output.find("not a regular file"), std::string::npos) << folder.output;
}

// Finding 7: memory grows with the run, not with the steps planned. A ring
// run planned for 10^8 steps (the old loop reserved gigabytes up front)
// stays small while it runs.
TEST(Reliability, MemoryDoesNotGrowWithTheStepsPlanned) {
  const auto dir = testing::FreshDir("rel_memory");
  const auto scenario = Variant(dir, "ring.yaml", "steps: 2000", "steps: 100000000");
  const auto out = dir / "out";
  const pid_t pid =
      Start("run " + scenario.string() + " --method cacc-oracle --quiet --no-render --out " + out.string());
  WaitForRows(out / "steps.csv", 200000);
  long peak_kb = 0;
  // The simulation runs in tandem's child process.
  std::ifstream children("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  pid_t child = 0;
  children >> child;
  ASSERT_GT(child, 0);
  std::ifstream status("/proc/" + std::to_string(child) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) peak_kb = std::stol(line.substr(6));
  }
  kill(pid, SIGTERM);
  EXPECT_EQ(Wait(pid), 128 + SIGTERM);
  EXPECT_GT(peak_kb, 0);
  EXPECT_LT(peak_kb, 400 * 1024) << "peak resident memory, kB";
}

// Finding 10: nothing listening on the TraCI port is one clear line, on
// this machine and at another address (127.0.0.2 is loopback too, and not
// "localhost": the path a remote host takes).
TEST(Reliability, ATraciPortWithNoServerIsOneLine) {
  for (const std::string host : {"localhost", "127.0.0.2"}) {
    const auto out = testing::FreshDir("rel_traci");
    const auto result =
        testing::RunCommand(kTandem + " run " + Shipped("paper.yaml") + " --traci 1 --traci-host " + host +
                            " --traci-connect-timeout 1 --quiet --no-render --out " + out.string());
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_NE(result.output.find("no SUMO server at " + host + ":1"), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("Retrying"), std::string::npos) << result.output;
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << "one line: " << result.output;
  }
}

}  // namespace
}  // namespace tandem
