// The catalogue of real DMPC QPs (tests/data/qp_catalogue/, recorded by
// bench/record_qp_catalogue.cpp from runs of the shipped scenarios at
// H = 5, 10 and 20): every backend solves every entry, to the same
// objective (relative 1e-6), within the bounds and rows (dense 1e-8, Clp
// and Ipopt 1e-7);
// where the dense solver reports a problem infeasible (a hard box the soft
// re-solve then relaxes), so do Clp and Ipopt.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "control/qp/qp_solver.h"

namespace tandem::control {
namespace {

constexpr double kObjectiveTolerance = 1e-6;  // relative, with a floor of 1e-6 absolute
constexpr double kViolationTolerance = 1e-8;
// Clp and Ipopt end inside their own tolerances. Clp runs with a primal
// tolerance of 1e-9 (at its default 1e-7 it ended 2.6e-6 off on one entry
// at H = 20). Ipopt is 3e-8 off on one entry even with bound_relax_factor 0
// and constr_viol_tol 1e-10. Both are held to 1e-7.
constexpr double kBackendToleranceViolation = 1e-7;

// TANDEM_QP_CATALOGUE points the test at another folder of entries (for
// example every QP of one run, from record_qp_catalogue --all).
std::filesystem::path CatalogueDir() {
  const char* other = std::getenv("TANDEM_QP_CATALOGUE");
  return other ? std::filesystem::path(other)
               : std::filesystem::path(TANDEM_SOURCE_DIR) / "tests" / "data" / "qp_catalogue";
}

// The entries of the catalogue (or of one of its folders): the top level
// holds the QPs of today's formulation; l1_tiebreak/ those recorded while
// stage 1's tie-break was 1e-6 |K| (docs/method.md 2.5), kept because
// their |K| auxiliaries carry a cost and stay in the dense solver's problem.
std::vector<std::filesystem::path> Entries(const std::string& folder = "", bool nested = true) {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path dir = folder.empty() ? CatalogueDir() : CatalogueDir() / folder;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    const bool top = entry.path().parent_path() == dir;
    if (entry.path().extension() == ".json" && (nested || top)) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<QpEntry> Triplets(const nlohmann::json& list) {
  std::vector<QpEntry> entries;
  for (const auto& e : list) entries.push_back({e.at(0).get<int>(), e.at(1).get<int>(), e.at(2).get<double>()});
  return entries;
}

struct Entry {
  std::string source;
  std::string dense_status;
  QpProblem problem;
};

Entry Load(const std::filesystem::path& file) {
  std::ifstream in(file);
  const nlohmann::json json = nlohmann::json::parse(in);
  Entry entry;
  entry.source = json.at("source").get<std::string>();
  entry.dense_status = json.at("dense_status").get<std::string>();
  QpProblem& p = entry.problem;
  p.q = json.at("q").get<std::vector<double>>();
  p.lower = json.at("lower").get<std::vector<double>>();
  p.upper = json.at("upper").get<std::vector<double>>();
  p.hessian = Triplets(json.at("hessian"));
  p.constraints = Triplets(json.at("constraints"));
  p.row_lower = json.at("row_lower").get<std::vector<double>>();
  p.row_upper = json.at("row_upper").get<std::vector<double>>();
  return entry;
}

TEST(QpCatalogue, IsThere) {
  const auto entries = Entries();
  EXPECT_GE(entries.size(), 60u);
  bool h20 = false, infeasible = false;
  for (const auto& file : entries) {
    h20 = h20 || file.filename().string().find("_h20_") != std::string::npos;
    infeasible = infeasible || Load(file).dense_status == "infeasible";
  }
  EXPECT_TRUE(h20) << "entries at H = 20";
  EXPECT_TRUE(infeasible) << "entries whose hard box is infeasible";
}

// Correctness, not speed: the runs' 1 s caps would cut Clp's H = 20
// solves short on a loaded machine (docs/benchmarks.md has the times).
void ExpectEveryBackendSolves(const std::vector<std::filesystem::path>& files) {
  ASSERT_FALSE(files.empty());
  const auto dense = MakeDenseSolver({20000, 60.0});
  const auto clp = MakeClpSolver({2000000, 60.0});
  IpoptOptions ipopt_options;
  ipopt_options.max_seconds = 60.0;
  const auto ipopt = MakeIpoptSolver(ipopt_options);
  for (const auto& file : files) {
    const Entry entry = Load(file);
    const std::string where = std::filesystem::relative(file, CatalogueDir()).string() + " (" + entry.source + ")";
    const QpResult d = dense->Solve(entry.problem);
    const QpResult c = clp->Solve(entry.problem);
    const QpResult i = ipopt->Solve(entry.problem);
    if (entry.dense_status == "infeasible") {
      EXPECT_EQ(d.status, QpStatus::kInfeasible) << where;
      // Clp's tolerance (1e-7) admits a point a hair outside: then its
      // "optimal" point must be outside the rows by more than 1e-8 too.
      EXPECT_TRUE(c.status != QpStatus::kOptimal || entry.problem.MaxViolation(c.x) > kViolationTolerance)
          << where << ": Clp calls it solved, off by " << entry.problem.MaxViolation(c.x);
      EXPECT_TRUE(i.status != QpStatus::kOptimal || entry.problem.MaxViolation(i.x) > kViolationTolerance)
          << where << ": Ipopt calls it solved, off by " << entry.problem.MaxViolation(i.x);
      continue;
    }
    ASSERT_EQ(d.status, QpStatus::kOptimal) << where;
    ASSERT_EQ(c.status, QpStatus::kOptimal) << where << ": Clp";
    ASSERT_EQ(i.status, QpStatus::kOptimal) << where << ": Ipopt";
    const double scale = std::max(1.0, std::abs(c.objective));
    EXPECT_NEAR(d.objective, c.objective, kObjectiveTolerance * scale) << where << ": dense against Clp";
    EXPECT_NEAR(i.objective, c.objective, kObjectiveTolerance * scale) << where << ": Ipopt against Clp";
    EXPECT_LE(entry.problem.MaxViolation(d.x), kViolationTolerance) << where << ": dense";
    EXPECT_LE(entry.problem.MaxViolation(c.x), kBackendToleranceViolation) << where << ": Clp";
    EXPECT_LE(entry.problem.MaxViolation(i.x), kBackendToleranceViolation) << where << ": Ipopt";
  }
}

// Two tests, so that ctest runs them side by side.
TEST(QpCatalogue, EveryBackendSolvesEveryEntryToTheSameObjective) { ExpectEveryBackendSolves(Entries("", false)); }
TEST(QpCatalogue, EveryBackendSolvesEveryEarlierEntryToo) {
  if (std::getenv("TANDEM_QP_CATALOGUE")) GTEST_SKIP() << "a folder of one's own: the first test has it";
  ExpectEveryBackendSolves(Entries("l1_tiebreak"));
}

}  // namespace
}  // namespace tandem::control
