#include "control/qp/abs_presolve.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tandem::control::qp_detail {
namespace {

std::size_t At(int i) { return static_cast<std::size_t>(i); }

// The rows with their one-sided reading: sign * normal'x >= bound (sign
// -1 for a <= row, 0 for a two-sided or an equal one).
struct Rows : RowEntries {
  std::vector<double> sign, bound;

  // The entry of `column` in row r as the >= form has it.
  double AtLeast(int r, int column) const {
    const auto* found = std::lower_bound(begin(r), end(r), column, [](const auto& e, int c) { return e.first < c; });
    return found != end(r) && found->first == column ? sign[At(r)] * found->second : 0.0;
  }
};

Rows ByRow(const QpProblem& p) {
  Rows rows;
  static_cast<RowEntries&>(rows) = RowsOf(p);
  rows.sign.assign(At(p.rows()), 0.0);
  rows.bound.assign(At(p.rows()), 0.0);
  for (int r = 0; r < p.rows(); ++r) {
    const bool low = p.row_lower[At(r)] > -kQpInfinity;
    const bool high = p.row_upper[At(r)] < kQpInfinity;
    if (low == high) continue;
    rows.sign[At(r)] = low ? 1.0 : -1.0;
    rows.bound[At(r)] = low ? p.row_lower[At(r)] : -p.row_upper[At(r)];
  }
  return rows;
}

// y >= |s'x - c| from its two defining rows, or nothing: each defining row
// reads kappa y + alpha'x >= bound, that is y >= bound / kappa - alpha'x / kappa,
// and the two must mirror each other.
bool AbsoluteValueOf(const Rows& rows, int y, const int (&defining)[2], AbsValue& out) {
  const int a = defining[0], b = defining[1];
  const double ka = rows.AtLeast(a, y), kb = rows.AtLeast(b, y);
  const double beta = rows.bound[At(a)] / ka;
  if (beta != -rows.bound[At(b)] / kb || rows.size(a) != rows.size(b)) return false;
  out = AbsValue{{}, -beta};
  for (const auto *ea = rows.begin(a), *eb = rows.begin(b); ea != rows.end(a); ++ea, ++eb) {
    if (ea->first != eb->first) return false;
    if (ea->first == y) continue;
    const double sa = -rows.sign[At(a)] * ea->second / ka;
    if (sa != rows.sign[At(b)] * eb->second / kb) return false;
    out.s.push_back({ea->first, sa});
  }
  return true;
}

struct Candidate {
  int column{};
  int defining[2]{};
  AbsValue value;  // over the original columns
};

// The candidates: no cost, no curvature, [0, inf), in one-sided rows only,
// two mirrored defining rows, and every other row tightened by y.
std::vector<Candidate> FindCandidates(const QpProblem& p, const Rows& rows, AbsScope scope) {
  std::vector<int> count(At(p.variables()), 0);
  std::vector<std::array<int, 2>> defining(At(p.variables()), {-1, -1});
  std::vector<bool> fits(At(p.variables()), true);
  for (const QpEntry& e : p.hessian) fits[At(e.row)] = fits[At(e.column)] = false;
  for (int r = 0; r < p.rows(); ++r) {
    for (const auto* e = rows.begin(r); e != rows.end(r); ++e) {
      const auto y = At(e->first);
      if (e->second == 0.0 || !fits[y]) continue;
      if (rows.sign[At(r)] == 0.0) {
        fits[y] = false;
      } else if (rows.sign[At(r)] * e->second > 0.0) {
        if (count[y] < 2) defining[y][At(count[y])] = r;
        ++count[y];
      }
    }
  }
  std::vector<Candidate> out;
  for (int y = 0; y < p.variables(); ++y) {
    const auto i = At(y);
    if (!fits[i] || count[i] != 2 || p.q[i] != 0.0 || p.lower[i] != 0.0 || p.upper[i] < kQpInfinity) continue;
    Candidate c{y, {defining[i][0], defining[i][1]}, {}};
    if (!AbsoluteValueOf(rows, y, c.defining, c.value)) continue;
    const bool of_one_variable = c.value.s.size() == 1 && c.value.c == 0.0;
    if (scope == AbsScope::kEvery || !of_one_variable) out.push_back(std::move(c));
  }
  return out;
}

// A candidate stays only if its defining rows hold no other candidate (so
// that |s'x - c| is over kept variables, and no defining row is another
// one's tightened row).
std::vector<Candidate> Independent(std::vector<Candidate> candidates, const Rows& rows, int variables) {
  std::vector<bool> is_candidate(At(variables), false);
  for (const Candidate& c : candidates) is_candidate[At(c.column)] = true;
  std::vector<Candidate> out;
  for (Candidate& c : candidates) {
    bool clean = true;
    for (const int r : c.defining) {
      for (const auto* e = rows.begin(r); e != rows.end(r); ++e)
        clean = clean && (e->first == c.column || !is_candidate[At(e->first)]);
    }
    if (clean) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

RowEntries RowsOf(const QpProblem& p) {
  RowEntries rows;
  rows.start.assign(At(p.rows()) + 1, 0);
  for (const QpEntry& e : p.constraints) ++rows.start[At(e.row) + 1];
  for (int r = 0; r < p.rows(); ++r) rows.start[At(r) + 1] += rows.start[At(r)];
  rows.entries.resize(p.constraints.size());
  std::vector<int> next(rows.start.begin(), rows.start.end() - 1);
  for (const QpEntry& e : p.constraints) rows.entries[At(next[At(e.row)]++)] = {e.column, e.value};
  int kept = 0;
  for (int r = 0; r < p.rows(); ++r) {
    auto* first = rows.entries.data() + rows.start[At(r)];
    auto* last = rows.entries.data() + rows.start[At(r) + 1];
    // Insertion sort: stable, in place and without allocation; a row's
    // entries are few and mostly in column order already.
    for (auto* e = first + (first != last ? 1 : 0); e < last; ++e) {
      const std::pair<int, double> moving = *e;
      auto* hole = e;
      for (; hole != first && (hole - 1)->first > moving.first; --hole) *hole = *(hole - 1);
      *hole = moving;
    }
    rows.start[At(r)] = kept;
    for (auto* e = first; e != last; ++e) {
      if (e != first && rows.entries[At(kept - 1)].first == e->first) {
        rows.entries[At(kept - 1)].second += e->second;
      } else {
        rows.entries[At(kept++)] = {e->first, 0.0 + e->second};
      }
    }
  }
  rows.start[At(p.rows())] = kept;
  rows.entries.resize(At(kept));
  return rows;
}

Presolved EliminateAbsoluteValues(const QpProblem& p, AbsScope scope) {
  const Rows rows = ByRow(p);
  const std::vector<Candidate> chosen = Independent(FindCandidates(p, rows, scope), rows, p.variables());
  Presolved out;
  QpProblem& reduced = out.reduced;
  reduced.q.reserve(p.q.size());
  reduced.lower.reserve(p.q.size());
  reduced.upper.reserve(p.q.size());
  reduced.hessian.reserve(p.hessian.size());
  reduced.constraints.reserve(p.constraints.size());
  reduced.row_lower.reserve(p.row_lower.size());
  reduced.row_upper.reserve(p.row_upper.size());
  std::vector<int> reduced_of(At(p.variables()), -1);
  std::vector<int> chosen_of(At(p.variables()), -1);  // index in chosen and in out.eliminated
  std::vector<bool> defining(At(p.rows()), false);
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const Candidate& c = chosen[i];
    chosen_of[At(c.column)] = static_cast<int>(i);
    defining[At(c.defining[0])] = defining[At(c.defining[1])] = true;
  }
  for (int i = 0; i < p.variables(); ++i) {
    if (chosen_of[At(i)] >= 0) continue;
    reduced_of[At(i)] = reduced.AddVariable(p.q[At(i)], p.lower[At(i)], p.upper[At(i)]);
    out.kept.push_back(i);
  }
  for (const QpEntry& e : p.hessian)
    reduced.hessian.push_back({reduced_of[At(e.row)], reduced_of[At(e.column)], e.value});
  out.eliminated.reserve(chosen.size());
  for (const Candidate& c : chosen) {
    AbsValue value = c.value;
    for (auto& entry : value.s) entry.first = reduced_of[At(entry.first)];
    out.eliminated.push_back({c.column, std::move(value)});
  }

  // A row holds a chosen y where its summed entry is nonzero; entries that
  // sum to zero leave a plain row plain (and are dropped from it below).
  std::vector<bool> has_candidate(At(p.rows()), false);
  for (int r = 0; r < p.rows(); ++r) {
    for (const auto* e = rows.begin(r); e != rows.end(r); ++e) {
      if (e->second != 0.0 && chosen_of[At(e->first)] >= 0) has_candidate[At(r)] = true;
    }
  }
  std::vector<int> plain_row(At(p.rows()), -1);
  for (int r = 0; r < p.rows(); ++r) {
    if (!has_candidate[At(r)]) plain_row[At(r)] = reduced.AddRow(p.row_lower[At(r)], p.row_upper[At(r)]);
  }
  for (const QpEntry& e : p.constraints) {
    if (plain_row[At(e.row)] >= 0 && reduced_of[At(e.column)] >= 0) {
      reduced.AddConstraint(plain_row[At(e.row)], reduced_of[At(e.column)], e.value);
    }
  }
  // A tightened row, normal'x >= bound with y at -weight: as
  // -normal_kept'x + sum weight |...| <= -bound.
  for (int r = 0; r < p.rows(); ++r) {
    if (!has_candidate[At(r)] || defining[At(r)]) continue;
    NormRow norm{{}, -rows.bound[At(r)], {}};
    for (const auto* e = rows.begin(r); e != rows.end(r); ++e) {
      const double value = rows.sign[At(r)] * e->second;
      if (const int abs = chosen_of[At(e->first)]; abs >= 0) {
        norm.terms.push_back({abs, -value});
      } else if (value != 0.0) {
        norm.linear.push_back({reduced_of[At(e->first)], -value});
      }
    }
    out.norm_rows.push_back(std::move(norm));
  }
  return out;
}

std::vector<double> Recover(const Presolved& presolved, const std::vector<double>& reduced_x, int variables) {
  std::vector<double> x(At(variables), 0.0);
  for (std::size_t i = 0; i < presolved.kept.size(); ++i) x[At(presolved.kept[i])] = reduced_x[i];
  for (const auto& [column, value] : presolved.eliminated) {
    double inner = -value.c;
    for (const auto& [reduced, coefficient] : value.s) inner += coefficient * reduced_x[At(reduced)];
    x[At(column)] = std::abs(inner);
  }
  return x;
}

}  // namespace tandem::control::qp_detail
