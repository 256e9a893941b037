#pragma once

#include <utility>
#include <vector>

#include "control/qp/qp_problem.h"

// A presolve of the dense backend: auxiliaries that only stand for an
// absolute value are taken out of the problem. A variable y >= 0 with no
// cost, no curvature and exactly two rows y >= s'x - c and y >= c - s'x,
// whose every other row it only tightens (it enters with a positive weight
// on the small side of a one-sided row), equals |s'x - c| at some optimum:
// lowering it to that keeps every row and the objective. Substituted, each
// row it tightens becomes a norm row,
//   linear'x + sum_y weight_y |s_y'x - c_y| <= upper,
// which the dense solver enforces through the facet that is most violated
// (docs/control.md, "Dense"). In the DMPC these are the w of the robust
// rows and the |K| of the promise (docs/method.md 2.4), in both stages:
// stage 1's tie-break is on K^2, not on |K|, so that its |K| carry no cost
// either (docs/method.md 2.5). Internal to control/qp.
namespace tandem::control::qp_detail {

using SparseRow = std::vector<std::pair<int, double>>;  // (column, value), by column

// A problem's rows by row, flat (one allocation, not one per row): row r's
// entries, duplicates summed in the order given and sorted by column, are
// entries[start[r] .. start[r + 1]].
struct RowEntries {
  std::vector<int> start;
  SparseRow entries;

  int size(int r) const { return start[static_cast<std::size_t>(r) + 1] - start[static_cast<std::size_t>(r)]; }
  const std::pair<int, double>* begin(int r) const { return entries.data() + start[static_cast<std::size_t>(r)]; }
  const std::pair<int, double>* end(int r) const { return entries.data() + start[static_cast<std::size_t>(r) + 1]; }
};
RowEntries RowsOf(const QpProblem& problem);

// |s'x - c|.
struct AbsValue {
  SparseRow s;
  double c{};
};

// weight |s'x - c| for the absolute value at index `abs` (of
// Presolved::eliminated, of DenseQp::abs_values): the norm rows share them,
// so each is evaluated once per iterate however many rows hold it.
struct NormTerm {
  int abs{};
  double weight{};
};

struct NormRow {
  SparseRow linear;
  double upper{};
  std::vector<NormTerm> terms;
};

struct Presolved {
  QpProblem reduced;               // the kept variables, in their order and the plain rows
  std::vector<NormRow> norm_rows;  // over the reduced variables
  std::vector<int> kept;           // reduced column -> original column
  struct Eliminated {
    int column{};    // original
    AbsValue value;  // over the reduced variables
  };
  std::vector<Eliminated> eliminated;
};

// Which auxiliaries go. kEvery: all that qualify. kCompound: only those of
// an expression of several variables, or with an offset (the DMPC's w);
// the absolute value of one variable (the promise's |K|) stays. Where many
// K sit at zero (the soft fallback at H = 20), the promise's norm rows
// took the facet search thousands of iterations that kCompound does not.
enum class AbsScope { kEvery, kCompound };

Presolved EliminateAbsoluteValues(const QpProblem& problem, AbsScope scope = AbsScope::kEvery);

// The original problem's point from the reduced one's.
std::vector<double> Recover(const Presolved& presolved, const std::vector<double>& reduced_x, int variables);

}  // namespace tandem::control::qp_detail
