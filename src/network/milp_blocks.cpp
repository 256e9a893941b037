#include "network/milp_blocks.h"

#include <algorithm>
#include <stdexcept>

namespace tandem::network {
namespace {

constexpr int kNoColumns = -1;
constexpr int kShared = -2;
// How far a shared row may be off at the blocks' solution and still count
// as kept: the solver's own feasibility tolerance, on 0/1 columns.
constexpr double kRowTolerance = 1e-7;

std::vector<int> RowBlocks(const MilpProblem& problem, const std::vector<int>& block_of_column) {
  std::vector<int> row_block(static_cast<std::size_t>(problem.rows()), kNoColumns);
  for (const MilpProblem::Entry& e : problem.entries) {
    int& block = row_block[static_cast<std::size_t>(e.row)];
    const int column_block = block_of_column[static_cast<std::size_t>(e.column)];
    if (block == kNoColumns) {
      block = column_block;
    } else if (block != column_block) {
      block = kShared;
    }
  }
  return row_block;
}

struct Block {
  MilpProblem problem;
  std::vector<int> columns;  // the whole problem's index of each local column
};

// The blocks, each with its columns, rows and entries in the whole
// problem's order, so that a problem of one block is that problem itself.
std::vector<Block> SplitBlocks(const MilpProblem& problem, const std::vector<int>& block_of_column,
                               const std::vector<int>& row_block, int blocks) {
  std::vector<Block> split(static_cast<std::size_t>(blocks));
  std::vector<int> local_column(block_of_column.size());
  for (std::size_t c = 0; c < block_of_column.size(); ++c) {
    Block& b = split[static_cast<std::size_t>(block_of_column[c])];
    local_column[c] = b.problem.AddColumn(problem.objective[c], problem.lower[c], problem.upper[c], problem.integer[c]);
    b.columns.push_back(static_cast<int>(c));
  }
  std::vector<int> local_row(row_block.size(), -1);
  for (std::size_t r = 0; r < row_block.size(); ++r) {
    if (row_block[r] < 0) continue;
    local_row[r] =
        split[static_cast<std::size_t>(row_block[r])].problem.AddRow(problem.row_lower[r], problem.row_upper[r]);
  }
  for (const MilpProblem::Entry& e : problem.entries) {
    const int block = row_block[static_cast<std::size_t>(e.row)];
    if (block < 0) continue;
    split[static_cast<std::size_t>(block)].problem.Add(local_row[static_cast<std::size_t>(e.row)],
                                                       local_column[static_cast<std::size_t>(e.column)], e.value);
  }
  return split;
}

bool KeepsSharedRows(const MilpProblem& problem, const std::vector<int>& row_block, const std::vector<double>& x) {
  std::vector<double> activity(row_block.size(), 0.0);
  for (const MilpProblem::Entry& e : problem.entries) {
    if (row_block[static_cast<std::size_t>(e.row)] == kShared) {
      activity[static_cast<std::size_t>(e.row)] += e.value * x[static_cast<std::size_t>(e.column)];
    }
  }
  for (std::size_t r = 0; r < row_block.size(); ++r) {
    if (row_block[r] >= 0) continue;  // a row of no columns has activity 0, checked alike
    if (activity[r] < problem.row_lower[r] - kRowTolerance || activity[r] > problem.row_upper[r] + kRowTolerance) {
      return false;
    }
  }
  return true;
}

}  // namespace

BlockSolve SolveByBlocks(const MilpProblem& problem, const std::vector<int>& block_of_column,
                         const MilpSolver& solver) {
  if (block_of_column.size() != static_cast<std::size_t>(problem.columns())) {
    throw std::invalid_argument("MILP blocks: expected " + std::to_string(problem.columns()) + " column blocks, got " +
                                std::to_string(block_of_column.size()));
  }
  BlockSolve solve;
  for (int block : block_of_column) {
    if (block < 0) throw std::invalid_argument("MILP blocks: expected blocks >= 0, got " + std::to_string(block));
    solve.blocks = std::max(solve.blocks, block + 1);
  }
  if (solve.blocks <= 1) {
    solve.result = solver.Solve(problem);
    return solve;
  }
  const std::vector<int> row_block = RowBlocks(problem, block_of_column);
  const std::vector<Block> split = SplitBlocks(problem, block_of_column, row_block, solve.blocks);
  MilpResult combined;
  combined.status = MilpStatus::kOptimal;
  combined.by_relaxation = true;
  combined.x.assign(static_cast<std::size_t>(problem.columns()), 0.0);
  bool solved = true;
  for (const Block& b : split) {
    const MilpResult part = solver.Solve(b.problem);
    combined.solve_time_s += part.solve_time_s;
    if (!part.has_solution()) {
      solved = false;
      break;
    }
    if (part.status != MilpStatus::kOptimal) combined.status = MilpStatus::kFeasible;
    combined.by_relaxation = combined.by_relaxation && part.by_relaxation;
    combined.nodes += part.nodes;
    combined.objective += part.objective;
    for (std::size_t c = 0; c < b.columns.size(); ++c) combined.x[static_cast<std::size_t>(b.columns[c])] = part.x[c];
  }
  if (solved && KeepsSharedRows(problem, row_block, combined.x)) {
    solve.result = std::move(combined);
    solve.by_blocks = true;
    return solve;
  }
  // Contention: the blocks' time is spent and counted with the whole solve.
  solve.result = solver.Solve(problem);
  solve.result.solve_time_s += combined.solve_time_s;
  return solve;
}

}  // namespace tandem::network
