#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/qp/qp_problem.h"

namespace tandem::control {

// Settings of the Ipopt backend. They are set in code: no options file is
// read and no banner is printed.
struct IpoptOptions {
  double tolerance{1e-9};
  int max_iterations{200};
  double max_seconds{1.0};  // Ipopt's max_cpu_time: a capped solve is an iteration limit
};

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  // Checks the problem's dimensions (throws std::invalid_argument with
  // "expected N, got M"), then solves. Numerical outcomes are statuses.
  QpResult Solve(const QpProblem& problem) const;
  virtual std::string name() const = 0;
  // Whether two threads may call Solve on this one solver at once. The
  // dense solver may; Clp and Ipopt are not relied on (Ipopt's sequential
  // MUMPS keeps global state), so their runs solve one QP at a time.
  virtual bool thread_safe() const { return false; }

 private:
  virtual QpResult DoSolve(const QpProblem& problem) const = 0;
};

// Caps on one solve; a capped solve returns kIterationLimit and the DMPC
// takes its fallback (docs/method.md 2.5a).
struct QpLimits {
  int max_iterations{20000};  // dense: constraints added and dropped (per attempt); Clp: simplex iterations
  double max_seconds{1.0};    // wall time, Clp and dense (Clp's leader QP stalled for 80 s at H = 10)
};

// The backends a run can choose (--qp): Tandem's dense active-set solver,
// Clp's quadratic primal simplex, Ipopt's interior point.
enum class QpBackend { kClp, kIpopt, kDense };
std::string QpBackendName(QpBackend backend);
std::optional<QpBackend> ParseQpBackend(const std::string& name);
std::vector<std::string> QpBackendNames();

std::unique_ptr<QpSolver> MakeClpSolver(const QpLimits& limits = {200000, 1.0});
std::unique_ptr<QpSolver> MakeIpoptSolver(const IpoptOptions& options = {});
std::unique_ptr<QpSolver> MakeDenseSolver(const QpLimits& limits = {});
std::unique_ptr<QpSolver> MakeQpSolver(QpBackend backend);

}  // namespace tandem::control
