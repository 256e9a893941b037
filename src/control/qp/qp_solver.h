#pragma once

#include <memory>
#include <string>

#include "control/qp/qp_problem.h"

namespace tandem::control {

// Settings of the Ipopt backend. They are set in code: no options file is
// read and no banner is printed.
struct IpoptOptions {
  double tolerance{1e-9};
  int max_iterations{200};
};

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  // Checks the problem's dimensions (throws std::invalid_argument with
  // "expected N, got M"), then solves. Numerical outcomes are statuses.
  QpResult Solve(const QpProblem& problem) const;
  virtual std::string name() const = 0;

 private:
  virtual QpResult DoSolve(const QpProblem& problem) const = 0;
};

std::unique_ptr<QpSolver> MakeClpSolver();
std::unique_ptr<QpSolver> MakeIpoptSolver(const IpoptOptions& options = {});
// "clp" or "ipopt"; throws std::invalid_argument otherwise.
std::unique_ptr<QpSolver> MakeQpSolver(const std::string& name);

}  // namespace tandem::control
