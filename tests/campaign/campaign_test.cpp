// `tandem campaign` end to end: the executable, real runs on SUMO, the
// SQLite database. Campaigns here are tiny (few runs, few steps).
#include <gtest/gtest.h>

#include <fstream>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <set>
#include <thread>

#include "campaign/results_db.h"
#include "test_support.h"

namespace tandem {
namespace {

using testing::FreshDir;
using testing::RunCommand;
using testing::SourceDir;

const std::string kTandem = TANDEM_EXECUTABLE;

// Two weights x two seeds x two methods, 20 steps of paper.yaml.
std::string TinyCampaign(const std::string& extra = "") {
  return "name: tiny\n"
         "scenario: " +
         (SourceDir() / "scenarios/paper.yaml").string() +
         "\n"
         "methods: [predicted, worst-case]\n"
         "seeds: {first: 1, count: 2}\n"
         "max_steps: 20\n"
         "grid:\n"
         "  control.weights.input: [0.1, 1]\n" +
         extra;
}

std::filesystem::path WriteCampaign(const std::filesystem::path& dir, const std::string& text) {
  const auto file = dir / "campaign.yaml";
  std::ofstream(file) << text;
  return file;
}

// Every row of `runs` but the columns that time a run or name its machine.
std::vector<std::string> StableRows(const std::filesystem::path& out) {
  campaign::ResultsDb db(out / "campaign.sqlite");
  std::string columns;
  for (const std::string& column : db.ColumnNames("runs")) {
    if (column == "wall_s" || column == "host") continue;
    columns += (columns.empty() ? "" : ", ") + campaign::Quoted(column);
  }
  std::vector<std::string> rows;
  for (const campaign::Row& row : db.Query("SELECT " + columns + " FROM runs ORDER BY run_id")) {
    std::string line;
    for (const campaign::Cell& cell : row) {
      if (const auto* text = std::get_if<std::string>(&cell)) line += *text;
      if (const auto* integer = std::get_if<std::int64_t>(&cell)) line += std::to_string(*integer);
      if (const auto* real = std::get_if<double>(&cell)) line += std::to_string(*real);
      line += "|";
    }
    rows.push_back(line);
  }
  return rows;
}

std::string MpiRun() {
  std::string command = std::string(MPIEXEC_EXECUTABLE) + " --oversubscribe";
  if (::getuid() == 0) command += " --allow-run-as-root";
  return command;
}

TEST(Campaign, OneAndTwoWorkersAndTwoMpiRanksGiveTheSameRows) {
  const auto dir = FreshDir("campaign_same_rows");
  const auto file = WriteCampaign(dir, TinyCampaign());
  const auto one =
      RunCommand(kTandem + " campaign " + file.string() + " --quiet --jobs 1 --out " + (dir / "one").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two =
      RunCommand(kTandem + " campaign " + file.string() + " --quiet --jobs 2 --out " + (dir / "two").string());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  const auto mpi = RunCommand(MpiRun() + " -n 2 " + kTandem + " campaign " + file.string() + " --quiet --out " +
                              (dir / "mpi").string());
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  const auto rows = StableRows(dir / "one");
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_EQ(StableRows(dir / "two"), rows);
  EXPECT_EQ(StableRows(dir / "mpi"), rows);
  for (const std::string& row : rows) EXPECT_NE(row.find("|ok|"), std::string::npos) << row;
  // The report and its plots come with a finished campaign.
  EXPECT_TRUE(std::filesystem::exists(dir / "one/report.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "one/runs.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "one/plots/ratio_vs_control_weights_input.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "one/plots/boxes.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "one/runs/v00-s0001-predicted/summary.json"));
}

// Processes whose command line names `text` (the campaign's folder).
int ProcessesNaming(const std::string& text) {
  int found = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "cmdline");
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find(text) != std::string::npos) ++found;
  }
  return found;
}

int CountRows(const std::filesystem::path& db_file) {
  if (!std::filesystem::exists(db_file)) return 0;
  try {
    campaign::ResultsDb db(db_file);
    if (!db.HasTable("runs")) return 0;
    return static_cast<int>(std::get<std::int64_t>(db.Query("SELECT COUNT(*) FROM runs").front().front()));
  } catch (const std::exception&) {
    return 0;
  }
}

TEST(Campaign, AKilledCampaignResumesToTheSameRowsWithoutDuplicates) {
  const auto dir = FreshDir("campaign_resume");
  const auto file = WriteCampaign(dir, TinyCampaign());
  const auto reference =
      RunCommand(kTandem + " campaign " + file.string() + " --quiet --jobs 1 --out " + (dir / "reference").string());
  ASSERT_EQ(reference.exit_code, 0) << reference.output;

  const auto out = dir / "killed";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(kTandem.c_str(), kTandem.c_str(), "campaign", file.c_str(), "--quiet", "--jobs", "1", "--out", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (CountRows(out / "campaign.sqlite") < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const int before = CountRows(out / "campaign.sqlite");
  ASSERT_GE(before, 3);
  ASSERT_LT(before, 8) << "the campaign finished before it was killed: nothing to resume";
  // No orphans: the runs and their simulation processes die with the campaign.
  const auto orphans_gone = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (ProcessesNaming(out.string()) > 0 && std::chrono::steady_clock::now() < orphans_gone) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(ProcessesNaming(out.string()), 0) << "a process of the killed campaign lives on";

  const auto again = RunCommand(kTandem + " campaign " + file.string() + " --jobs 1 --out " + out.string());
  EXPECT_EQ(again.exit_code, 2) << "a folder with a campaign needs --resume or --force: " << again.output;
  const auto resumed = RunCommand(kTandem + " campaign " + file.string() + " --resume --jobs 2 --out " + out.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("(" + std::to_string(before) + " recorded before)"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(StableRows(out), StableRows(dir / "reference"));
  const auto done = RunCommand(kTandem + " campaign " + file.string() + " --resume --quiet --out " + out.string());
  ASSERT_EQ(done.exit_code, 0) << done.output;
  EXPECT_EQ(CountRows(out / "campaign.sqlite"), 8);
  campaign::ResultsDb db(out / "campaign.sqlite");
  EXPECT_EQ(std::get<std::int64_t>(db.Query("SELECT COUNT(*) FROM runs WHERE status != 'ok'").front().front()), 0);
  // Each row holds its run's health block: the paper's runs are clean.
  EXPECT_EQ(std::get<std::int64_t>(
                db.Query("SELECT COUNT(*) FROM runs WHERE health_clean = 1 AND emergency_brakes = 0").front().front()),
            8);
}

// A scenario edited while its campaign runs: the campaign stops, records no
// row of the edited file, exits 2 saying so; --resume refuses the changed
// file, and with the file restored it completes to the reference rows.
TEST(Campaign, AScenarioEditedMidCampaignMixesNoRows) {
  const auto dir = FreshDir("campaign_edited");
  std::string scenario = testing::ReadFile(SourceDir() / "scenarios/paper.yaml");
  scenario.replace(scenario.find("../sumo_networks"), 16, (SourceDir() / "sumo_networks").string());
  std::ofstream(dir / "paper.yaml") << scenario;
  std::string text = TinyCampaign();
  text.replace(text.find((SourceDir() / "scenarios/paper.yaml").string()),
               (SourceDir() / "scenarios/paper.yaml").string().size(), (dir / "paper.yaml").string());
  const auto file = WriteCampaign(dir, text);
  const auto reference =
      RunCommand(kTandem + " campaign " + file.string() + " --quiet --jobs 1 --out " + (dir / "reference").string());
  ASSERT_EQ(reference.exit_code, 0) << reference.output;
  const std::vector<std::string> reference_rows = StableRows(dir / "reference");

  const auto out = dir / "edited";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string log = (dir / "edited.log").string();
    ::execl("/bin/sh", "sh", "-c",
            ("exec " + kTandem + " campaign " + file.string() + " --quiet --jobs 1 --out " + out.string() + " > " +
             log + " 2>&1")
                .c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int status = 0;
  bool exited = false;  // early, by itself: its log says why
  while (CountRows(out / "campaign.sqlite") < 2 && std::chrono::steady_clock::now() < deadline) {
    exited = ::waitpid(pid, &status, WNOHANG) == pid;
    if (exited) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::string edited = scenario;
  edited.replace(edited.find("{step: 10, accel_mps2: 1.5"), 26, "{step: 10, accel_mps2: 2.5");  // other costs
  std::ofstream(dir / "paper.yaml") << edited;
  if (!exited) ::waitpid(pid, &status, 0);
  const std::string log = testing::ReadFile(dir / "edited.log");
  ASSERT_TRUE(WIFEXITED(status));
  const int rows = CountRows(out / "campaign.sqlite");
  if (rows < 8) {
    EXPECT_EQ(WEXITSTATUS(status), 2) << log;
    EXPECT_NE(log.find("changed while it ran"), std::string::npos) << log;
  }
  for (const std::string& row : StableRows(out)) {
    EXPECT_NE(std::find(reference_rows.begin(), reference_rows.end(), row), reference_rows.end())
        << "a row of the edited scenario: " << row;
  }
  const auto refused = RunCommand(kTandem + " campaign " + file.string() + " --resume --quiet --out " + out.string());
  EXPECT_EQ(refused.exit_code, rows < 8 ? 2 : 0) << refused.output;
  std::ofstream(dir / "paper.yaml") << scenario;
  const auto resumed = RunCommand(kTandem + " campaign " + file.string() + " --resume --quiet --out " + out.string());
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(StableRows(out), reference_rows);
}

TEST(Campaign, AFailingVariantIsRecordedAndTheOthersComplete) {
  const auto dir = FreshDir("campaign_failing");
  // A network SUMO cannot load, past the checks that network_check: false skips.
  std::ofstream(dir / "broken.net.xml") << "<net version=\"1.9\"><edge id=\"hw\"><lane id=\"hw_0\" index=\"0\" "
                                           "speed=\"30\" length=\"100\" shape=\"0,0 100,0\"/></edge></net>\n";
  const std::string text =
      "name: failing\n"
      "scenario: " +
      (SourceDir() / "scenarios/paper.yaml").string() +
      "\n"
      "methods: [predicted]\n"
      "seeds: [1]\n"
      "max_steps: 10\n"
      "network_check: false\n"
      "grid:\n"
      "  sumo.network: [" +
      (SourceDir() / "sumo_networks/highway/highway.net.xml").string() + ", " + (dir / "broken.net.xml").string() +
      "]\n";
  const auto file = WriteCampaign(dir, text);
  const auto result = RunCommand(kTandem + " campaign " + file.string() + " --jobs 2 --out " + (dir / "out").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("1 ok, 1 failed"), std::string::npos) << result.output;
  campaign::ResultsDb db(dir / "out/campaign.sqlite");
  const auto rows = db.Query("SELECT run_id, status, reason FROM runs ORDER BY run_id");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(std::get<std::string>(rows[0][1]), "ok");
  EXPECT_EQ(std::get<std::string>(rows[1][1]), "failed");
  EXPECT_NE(std::get<std::string>(rows[1][2]).find("SUMO failed while loading"), std::string::npos)
      << std::get<std::string>(rows[1][2]);
}

TEST(Campaign, ABrokenCampaignFileGivesExit2WithItsLine) {
  const auto dir = FreshDir("campaign_broken");
  const auto unknown = RunCommand(kTandem + " campaign " +
                                  WriteCampaign(dir, TinyCampaign() + "  control.weights.speed: [1, fast]\n").string() +
                                  " --out " + (dir / "out").string());
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("campaign.yaml:8 (grid control.weights.speed: fast): field 'control.weights.speed' "
                                "has value 'fast'; expected a number"),
            std::string::npos)
      << unknown.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out/runs")) << "no run may start before every variant is checked";
  const auto method =
      RunCommand(kTandem + " campaign " +
                 WriteCampaign(dir, "name: x\nscenario: " + (SourceDir() / "scenarios/paper.yaml").string() +
                                        "\nmethods: [predicted, telepathy]\nseeds: [1]\n")
                     .string());
  EXPECT_EQ(method.exit_code, 2) << method.output;
  EXPECT_NE(method.output.find("campaign.yaml:3: field 'methods' has value 'telepathy'; expected one of:"),
            std::string::npos)
      << method.output;
}

// --by pools the variants by one grid path: a row per value and method, and
// a last group over all of them; each run against its own variant's and
// seed's baselines (docs/campaigns.md).
TEST(Campaign, AReportByAGridPathPoolsItsVariantsAndEndsWithAll) {
  const auto dir = FreshDir("campaign_report_by");
  std::string text = "name: by\nscenario: ";
  text += (SourceDir() / "scenarios/paper.yaml").string();
  text += "\nmethods: [codesign, worst-case, latest]\nseeds: {first: 1, count: 2}\nmax_steps: 20\n";
  text += "grid:\n  control.weights.input: [0.1, 1]\n  control.codesign.commitment: [likely, none]\n";
  const auto file = WriteCampaign(dir, text);
  const auto out = dir / "out";
  const auto ran = RunCommand(kTandem + " campaign " + file.string() + " --quiet --format png --out " + out.string());
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  const auto report =
      RunCommand(kTandem + " campaign report " + out.string() + " --format png --by control.codesign.commitment");
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_NE(report.output.find("/ latest"), std::string::npos) << report.output;
  const auto rows = testing::ReadCsv(out / "report_by.csv");
  ASSERT_EQ(rows.size(), 9u) << "likely, none and all, three methods each";
  std::map<std::string, int> runs_of_group;
  for (const auto& row : rows) {
    runs_of_group[row.at("control.codesign.commitment")] += std::stoi(row.at("runs"));
    if (row.at("method") == "latest") {
      EXPECT_EQ(std::stod(row.at("ratio_to_latest_median")), 1.0);
    }
    if (row.at("method") == "worst-case") {
      EXPECT_EQ(std::stod(row.at("ratio_to_worst_case_median")), 1.0);
    }
  }
  EXPECT_EQ(runs_of_group["likely"], 12) << "2 weights x 2 seeds x 3 methods";
  EXPECT_EQ(runs_of_group["none"], 12);
  EXPECT_EQ(runs_of_group["all"], 24);
  const auto unknown = RunCommand(kTandem + " campaign report " + out.string() + " --format png --by control.nothing");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("'control.nothing' is not a grid path"), std::string::npos) << unknown.output;
  EXPECT_NE(unknown.output.find("control.codesign.commitment"), std::string::npos) << unknown.output;
}

}  // namespace
}  // namespace tandem
