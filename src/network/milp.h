#pragma once

#include <memory>
#include <string>
#include <vector>

// A small mixed-integer linear program and the interface of its solvers.
// The R-PNC schedule is built as a MilpProblem; CBC solves it behind
// MilpSolver, and no solver type appears in this header.
namespace tandem::network {

constexpr double kMilpInfinity = 1e30;

struct MilpProblem {
  // Columns.
  std::vector<double> objective;
  std::vector<double> lower;
  std::vector<double> upper;
  std::vector<bool> integer;
  // Rows: row_lower <= sum of entries <= row_upper.
  struct Entry {
    int row{};
    int column{};
    double value{};
  };
  std::vector<Entry> entries;
  std::vector<double> row_lower;
  std::vector<double> row_upper;

  int columns() const { return static_cast<int>(objective.size()); }
  int rows() const { return static_cast<int>(row_lower.size()); }

  int AddColumn(double cost, double low, double high, bool is_integer);
  int AddRow(double low, double high);
  void Add(int row, int column, double value) { entries.push_back({row, column, value}); }
};

enum class MilpStatus { kOptimal, kFeasible, kInfeasible, kLimitReached, kError };
std::string MilpStatusName(MilpStatus status);

struct MilpResult {
  MilpStatus status{MilpStatus::kError};
  std::vector<double> x;
  double objective{};
  int nodes{};
  bool by_relaxation{false};  // the LP relaxation was integral: no branch and bound was needed
  double solve_time_s{};
  bool has_solution() const { return status == MilpStatus::kOptimal || status == MilpStatus::kFeasible; }
};

struct MilpOptions {
  double time_limit_s{1.0};
  // LP relaxations with more columns than this go to Clp's primal simplex
  // (with presolve); the rest to Clp's own choice (its dual). On the
  // contended 100-vehicle cell (9719 columns) the primal takes 24 ms and
  // the dual 36; below 5000 columns the primal is 5 to 15 % slower
  // (docs/benchmarks.md, "R-PNC step"). The optimum is the same; among tied
  // schedules the two may pick different ones.
  int primal_above_columns{5000};
  // Clp's presolve before the relaxation. Off, its dual simplex starts at
  // once: half the time on a corridor's many small per-flow blocks
  // (docs/benchmarks.md, "Corridor"); tied schedules may differ.
  bool presolve{true};
};

class MilpSolver {
 public:
  virtual ~MilpSolver() = default;
  // Checks the problem's dimensions (throws std::invalid_argument with
  // "expected N, got M"), then solves. Never prints.
  MilpResult Solve(const MilpProblem& problem, const std::vector<double>& warm_start = {}) const;

 private:
  virtual MilpResult DoSolve(const MilpProblem& problem, const std::vector<double>& warm_start) const = 0;
};

std::unique_ptr<MilpSolver> MakeCbcSolver(const MilpOptions& options = {});

}  // namespace tandem::network
