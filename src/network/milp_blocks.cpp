#include "network/milp_blocks.h"

#include <algorithm>
#include <atomic>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <thread>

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

// Solves every block, on up to `threads` threads; parts[b] is block b's.
std::vector<MilpResult> SolveAll(const std::vector<Block>& blocks, const MilpSolver& solver, int threads) {
  std::vector<MilpResult> parts(blocks.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t b = next++; b < blocks.size(); b = next++) parts[b] = solver.Solve(blocks[b].problem);
  };
  const std::size_t helpers = std::min(static_cast<std::size_t>(std::max(threads, 1)), blocks.size()) - 1;
  std::vector<std::thread> pool;
  for (std::size_t i = 0; i < helpers; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return parts;
}

// The blocks' solutions as one, in block order; nothing if a block has none.
std::optional<MilpResult> Combine(const MilpProblem& problem, const std::vector<Block>& blocks,
                                  const std::vector<MilpResult>& parts, double& solve_time_s) {
  MilpResult combined;
  combined.status = MilpStatus::kOptimal;
  combined.by_relaxation = true;
  combined.x.assign(static_cast<std::size_t>(problem.columns()), 0.0);
  bool solved = true;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const MilpResult& part = parts[b];
    solve_time_s += part.solve_time_s;
    if (!part.has_solution()) solved = false;
    if (!solved) continue;
    if (part.status != MilpStatus::kOptimal) combined.status = MilpStatus::kFeasible;
    combined.by_relaxation = combined.by_relaxation && part.by_relaxation;
    combined.nodes += part.nodes;
    combined.objective += part.objective;
    for (std::size_t c = 0; c < blocks[b].columns.size(); ++c)
      combined.x[static_cast<std::size_t>(blocks[b].columns[c])] = part.x[c];
  }
  if (!solved) return std::nullopt;
  return combined;
}

// The root of a's set in a union-find forest, halving the path on the way.
int Find(std::vector<int>& parent, int a) {
  while (parent[static_cast<std::size_t>(a)] != a)
    a = parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
  return a;
}

// Merges the blocks whose columns meet in a shared row that x breaks;
// renumbers the blocks 0..n-1 in order of their first column. Returns
// false if no row is broken.
bool MergeBroken(const MilpProblem& problem, const std::vector<int>& row_block, const std::vector<double>& x,
                 std::vector<int>& block_of_column, int blocks) {
  std::vector<double> activity(row_block.size(), 0.0);
  for (const MilpProblem::Entry& e : problem.entries) {
    if (row_block[static_cast<std::size_t>(e.row)] == kShared)
      activity[static_cast<std::size_t>(e.row)] += e.value * x[static_cast<std::size_t>(e.column)];
  }
  std::vector<bool> broken(row_block.size(), false);
  bool any = false;
  for (std::size_t r = 0; r < row_block.size(); ++r) {
    broken[r] = row_block[r] == kShared && (activity[r] < problem.row_lower[r] - kRowTolerance ||
                                            activity[r] > problem.row_upper[r] + kRowTolerance);
    any = any || broken[r];
  }
  if (!any) return false;
  std::vector<int> parent(static_cast<std::size_t>(blocks));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> first_of_row(row_block.size(), -1);
  for (const MilpProblem::Entry& e : problem.entries) {
    if (!broken[static_cast<std::size_t>(e.row)]) continue;
    int& first = first_of_row[static_cast<std::size_t>(e.row)];
    const int block = block_of_column[static_cast<std::size_t>(e.column)];
    if (first < 0) {
      first = block;
    } else {
      parent[static_cast<std::size_t>(Find(parent, block))] = Find(parent, first);
    }
  }
  std::vector<int> renumbered(static_cast<std::size_t>(blocks), -1);
  int next = 0;
  for (int& block : block_of_column) {
    int& id = renumbered[static_cast<std::size_t>(Find(parent, block))];
    if (id < 0) id = next++;
    block = id;
  }
  return true;
}

}  // namespace

BlockSolve SolveByBlocks(const MilpProblem& problem, const std::vector<int>& block_of_column, const MilpSolver& solver,
                         Contention contention, int threads) {
  if (block_of_column.size() != static_cast<std::size_t>(problem.columns())) {
    throw std::invalid_argument("MILP blocks: expected " + std::to_string(problem.columns()) + " column blocks, got " +
                                std::to_string(block_of_column.size()));
  }
  BlockSolve solve;
  for (int block : block_of_column) {
    if (block < 0) throw std::invalid_argument("MILP blocks: expected blocks >= 0, got " + std::to_string(block));
    solve.blocks = std::max(solve.blocks, block + 1);
  }
  solve.merged_blocks = solve.blocks;
  if (solve.blocks <= 1) {
    solve.result = solver.Solve(problem);
    return solve;
  }
  std::vector<int> blocks_now = block_of_column;
  double solve_time_s = 0.0;
  for (int blocks = solve.blocks;;) {
    const std::vector<int> row_block = RowBlocks(problem, blocks_now);
    const std::vector<Block> split = SplitBlocks(problem, blocks_now, row_block, blocks);
    const std::optional<MilpResult> combined = Combine(problem, split, SolveAll(split, solver, threads), solve_time_s);
    if (combined && KeepsSharedRows(problem, row_block, combined->x)) {
      solve.result = *combined;
      solve.result.solve_time_s = solve_time_s;
      solve.by_blocks = true;
      solve.merged_blocks = blocks;
      return solve;
    }
    // A block without a solution, or the last merge: solve the whole.
    if (contention == Contention::kSolveWhole || !combined ||
        !MergeBroken(problem, row_block, combined->x, blocks_now, blocks)) {
      break;
    }
    blocks = *std::max_element(blocks_now.begin(), blocks_now.end()) + 1;
    if (blocks <= 1) break;
  }
  // Contention: the blocks' time is spent and counted with the whole solve.
  solve.result = solver.Solve(problem);
  solve.result.solve_time_s += solve_time_s;
  solve.merged_blocks = 1;
  return solve;
}

}  // namespace tandem::network
