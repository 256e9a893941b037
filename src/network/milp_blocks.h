#pragma once

#include <vector>

#include "network/milp.h"

// The R-PNC schedule without contention (docs/method.md 1.5, "Flow by
// flow"): the MILP falls apart into one small problem per flow, tied
// together only by the capacity rows of the groups the flows share. Each
// block is solved alone; where the blocks' solutions together keep every
// shared row, they are an optimum of the whole problem (dropping rows only
// lowers the optimum, and this point reaches it). Otherwise the whole
// problem is solved as before, or the blocks that broke a row are merged
// and solved again: the same argument holds for any partition.
namespace tandem::network {

struct BlockSolve {
  MilpResult result;
  bool by_blocks{false};  // the blocks' solutions kept every shared row
  int blocks{};           // the blocks it started from
  int merged_blocks{};    // under merging: the blocks it ended with
};

// What to do when the blocks' solutions break a shared row.
enum class Contention {
  kSolveWhole,   // solve the whole problem (the paper's cell: one shared resource)
  kMergeBlocks,  // merge the blocks that break a row and solve those again, until every shared row holds
                 // (a corridor: only the flows of a contended cell are solved together, docs/method.md 1.7)
};

// `block_of_column[c]` names the block of column c (0..n-1). A row belongs to
// the block of its columns, or is shared when they span several. A problem
// of one block is solved whole. The blocks are solved on `threads` threads;
// the result does not depend on how many.
BlockSolve SolveByBlocks(const MilpProblem& problem, const std::vector<int>& block_of_column, const MilpSolver& solver,
                         Contention contention = Contention::kSolveWhole, int threads = 1);

}  // namespace tandem::network
