#include "control/qp/abs_presolve.h"

#include <cmath>
#include <map>

namespace tandem::control::qp_detail {
namespace {

std::size_t At(int i) { return static_cast<std::size_t>(i); }

// A one-sided row as `normal'x >= bound` (a <= row negated); none for a
// two-sided or an equal row.
struct AtLeast {
  std::map<int, double> normal;
  double bound{};
  bool one_sided{false};
};

std::vector<AtLeast> RowsAsAtLeast(const QpProblem& p) {
  std::vector<AtLeast> rows(At(p.rows()));
  for (const QpEntry& e : p.constraints) rows[At(e.row)].normal[e.column] += e.value;
  for (int r = 0; r < p.rows(); ++r) {
    AtLeast& row = rows[At(r)];
    const bool low = p.row_lower[At(r)] > -kQpInfinity;
    const bool high = p.row_upper[At(r)] < kQpInfinity;
    row.one_sided = low != high;
    if (!row.one_sided) continue;
    row.bound = low ? p.row_lower[At(r)] : -p.row_upper[At(r)];
    if (!low) {
      for (auto& [column, value] : row.normal) value = -value;
    }
  }
  return rows;
}

// y >= beta + s'x, from the >= row kappa y + alpha'x >= bound.
struct Lower {
  std::map<int, double> s;
  double beta{};
};

Lower LowerBoundOn(const AtLeast& row, int y) {
  const double kappa = row.normal.at(y);
  Lower out;
  out.beta = row.bound / kappa;
  for (const auto& [column, value] : row.normal) {
    if (column != y) out.s[column] = -value / kappa;
  }
  return out;
}

bool Mirrored(const Lower& a, const Lower& b) {
  if (a.beta != -b.beta || a.s.size() != b.s.size()) return false;
  for (const auto& [column, value] : a.s) {
    const auto other = b.s.find(column);
    if (other == b.s.end() || other->second != -value) return false;
  }
  return true;
}

struct Candidate {
  int column{};
  int defining[2]{};
  Lower lower;  // y >= |s'x + beta|
};

// The candidates: no cost, no curvature, [0, inf), two mirrored defining
// rows, and every other row tightened by y.
std::vector<Candidate> FindCandidates(const QpProblem& p, const std::vector<AtLeast>& rows) {
  std::vector<std::vector<int>> rows_of(At(p.variables()));
  for (int r = 0; r < p.rows(); ++r) {
    for (const auto& [column, value] : rows[At(r)].normal) {
      if (value != 0.0) rows_of[At(column)].push_back(r);
    }
  }
  std::vector<bool> curved(At(p.variables()), false);
  for (const QpEntry& e : p.hessian) curved[At(e.row)] = curved[At(e.column)] = true;
  std::vector<Candidate> out;
  for (int y = 0; y < p.variables(); ++y) {
    if (p.q[At(y)] != 0.0 || curved[At(y)] || p.lower[At(y)] != 0.0 || p.upper[At(y)] < kQpInfinity) continue;
    std::vector<int> defining;
    bool fits = true;
    for (const int r : rows_of[At(y)]) {
      const AtLeast& row = rows[At(r)];
      if (!row.one_sided) fits = false;
      if (fits && row.normal.at(y) > 0.0) defining.push_back(r);
    }
    if (!fits || defining.size() != 2) continue;
    const Lower first = LowerBoundOn(rows[At(defining[0])], y);
    if (!Mirrored(first, LowerBoundOn(rows[At(defining[1])], y))) continue;
    out.push_back({y, {defining[0], defining[1]}, first});
  }
  return out;
}

// A candidate stays only if its defining rows hold no other candidate (so
// that |s'x + beta| is over kept variables) and are not another one's
// tightened rows.
std::vector<Candidate> Independent(std::vector<Candidate> candidates, const std::vector<AtLeast>& rows, int variables) {
  std::vector<bool> is_candidate(At(variables), false);
  for (const Candidate& c : candidates) is_candidate[At(c.column)] = true;
  std::vector<Candidate> out;
  for (const Candidate& c : candidates) {
    bool clean = true;
    for (const int r : c.defining) {
      for (const auto& [column, value] : rows[At(r)].normal) clean = clean && (column == c.column || !is_candidate[At(column)]);
    }
    if (clean) out.push_back(c);
  }
  return out;
}

}  // namespace

Presolved EliminateAbsoluteValues(const QpProblem& p) {
  const std::vector<AtLeast> rows = RowsAsAtLeast(p);
  const std::vector<Candidate> chosen = Independent(FindCandidates(p, rows), rows, p.variables());
  Presolved out;
  std::vector<int> reduced_of(At(p.variables()), -1);
  std::vector<const Candidate*> candidate_of(At(p.variables()), nullptr);
  std::vector<bool> defining(At(p.rows()), false);
  for (const Candidate& c : chosen) {
    candidate_of[At(c.column)] = &c;
    defining[At(c.defining[0])] = defining[At(c.defining[1])] = true;
  }
  for (int i = 0; i < p.variables(); ++i) {
    if (candidate_of[At(i)]) continue;
    reduced_of[At(i)] = out.reduced.AddVariable(p.q[At(i)], p.lower[At(i)], p.upper[At(i)]);
    out.kept.push_back(i);
  }
  for (const QpEntry& e : p.hessian) out.reduced.hessian.push_back({reduced_of[At(e.row)], reduced_of[At(e.column)], e.value});
  auto term_of = [&](const Candidate& c, double weight) {
    AbsTerm term{{}, -c.lower.beta, weight};
    for (const auto& [column, value] : c.lower.s) term.s.push_back({reduced_of[At(column)], value});
    return term;
  };
  for (const Candidate& c : chosen) out.eliminated.push_back({c.column, term_of(c, 1.0)});

  std::vector<bool> has_candidate(At(p.rows()), false);
  for (const QpEntry& e : p.constraints) has_candidate[At(e.row)] = has_candidate[At(e.row)] || candidate_of[At(e.column)];
  std::vector<int> plain_row(At(p.rows()), -1);
  for (int r = 0; r < p.rows(); ++r) {
    if (!has_candidate[At(r)]) plain_row[At(r)] = out.reduced.AddRow(p.row_lower[At(r)], p.row_upper[At(r)]);
  }
  for (const QpEntry& e : p.constraints) {
    if (plain_row[At(e.row)] >= 0) out.reduced.AddConstraint(plain_row[At(e.row)], reduced_of[At(e.column)], e.value);
  }
  // A tightened row, normal'x >= bound with y at -weight: as
  // -normal_kept'x + sum weight |...| <= -bound.
  for (int r = 0; r < p.rows(); ++r) {
    if (!has_candidate[At(r)] || defining[At(r)]) continue;
    NormRow norm{{}, -rows[At(r)].bound, {}};
    for (const auto& [column, value] : rows[At(r)].normal) {
      if (const Candidate* c = candidate_of[At(column)]) {
        norm.terms.push_back(term_of(*c, -value));
      } else if (value != 0.0) {
        norm.linear.push_back({reduced_of[At(column)], -value});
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
