// The Ipopt backend of QpSolver: the QP as an Ipopt TNLP with constant
// derivatives. Options are set in code; no options file, no banner.
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <chrono>

#include "control/qp/qp_solver.h"

namespace tandem::control {
namespace {

class QpNlp final : public Ipopt::TNLP {
 public:
  explicit QpNlp(const QpProblem& problem)
      : problem_(problem), x_(static_cast<std::size_t>(problem.variables()), 0.0) {}

  const std::vector<double>& x() const { return x_; }
  Ipopt::SolverReturn status() const { return status_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_.variables();
    m = problem_.rows();
    nnz_jac_g = static_cast<Ipopt::Index>(problem_.constraints.size());
    nnz_h_lag = static_cast<Ipopt::Index>(problem_.hessian.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = Clip(problem_.lower[static_cast<std::size_t>(i)]);
      x_u[i] = Clip(problem_.upper[static_cast<std::size_t>(i)]);
    }
    for (Ipopt::Index r = 0; r < m; ++r) {
      g_l[r] = Clip(problem_.row_lower[static_cast<std::size_t>(r)]);
      g_u[r] = Clip(problem_.row_upper[static_cast<std::size_t>(r)]);
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x) {
      for (Ipopt::Index i = 0; i < n; ++i) {
        const auto j = static_cast<std::size_t>(i);
        const double lo = problem_.lower[j];
        const double hi = problem_.upper[j];
        x[i] = lo > -kQpInfinity && hi < kQpInfinity ? 0.5 * (lo + hi)
                                                     : (lo > -kQpInfinity ? lo : (hi < kQpInfinity ? hi : 0.0));
      }
    }
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    obj_value = problem_.Objective(std::vector<double>(x, x + n));
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    for (Ipopt::Index i = 0; i < n; ++i) grad_f[i] = problem_.q[static_cast<std::size_t>(i)];
    for (const QpEntry& e : problem_.hessian) {
      grad_f[e.row] += e.value * x[e.column];
      if (e.row != e.column) grad_f[e.column] += e.value * x[e.row];
    }
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    for (Ipopt::Index r = 0; r < m; ++r) g[r] = 0.0;
    for (const QpEntry& e : problem_.constraints) g[e.row] += e.value * x[e.column];
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* i_row,
                  Ipopt::Index* j_col, Ipopt::Number* values) override {
    for (std::size_t k = 0; k < problem_.constraints.size(); ++k) {
      if (values == nullptr) {
        i_row[k] = problem_.constraints[k].row;
        j_col[k] = problem_.constraints[k].column;
      } else {
        values[k] = problem_.constraints[k].value;
      }
    }
    return true;
  }

  // Ipopt takes the lower triangle of the Lagrangian's Hessian: for a QP with
  // linear constraints, sigma_f P.
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index, const Ipopt::Number*,
              bool, Ipopt::Index, Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) override {
    for (std::size_t k = 0; k < problem_.hessian.size(); ++k) {
      if (values == nullptr) {
        i_row[k] = problem_.hessian[k].column;
        j_col[k] = problem_.hessian[k].row;
      } else {
        values[k] = obj_factor * problem_.hessian[k].value;
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_.assign(x, x + n);
  }

 private:
  static double Clip(double v) { return v >= kQpInfinity ? 2e19 : (v <= -kQpInfinity ? -2e19 : v); }

  const QpProblem& problem_;
  std::vector<double> x_;
  Ipopt::SolverReturn status_{Ipopt::INTERNAL_ERROR};
};

class IpoptQpSolver final : public QpSolver {
 public:
  explicit IpoptQpSolver(const IpoptOptions& options) : options_(options) {}
  std::string name() const override { return "ipopt"; }

 private:
  QpResult DoSolve(const QpProblem& problem) const override {
    const auto start = std::chrono::steady_clock::now();
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetIntegerValue("print_level", 0);
    app->Options()->SetStringValue("sb", "yes");  // no banner
    app->Options()->SetNumericValue("tol", options_.tolerance);
    // Ipopt relaxes bounds by 1e-8 by default: the catalogue holds every
    // backend to violations of at most 1e-8.
    app->Options()->SetNumericValue("bound_relax_factor", 0.0);
    app->Options()->SetNumericValue("constr_viol_tol", 1e-10);
    app->Options()->SetIntegerValue("max_iter", options_.max_iterations);
    app->Options()->SetNumericValue("max_cpu_time", options_.max_seconds);
    app->Options()->SetStringValue("hessian_constant", "yes");
    app->Options()->SetStringValue("jac_c_constant", "yes");
    app->Options()->SetStringValue("jac_d_constant", "yes");
    app->Options()->SetStringValue("mu_strategy", "adaptive");
    QpResult result;
    if (app->Initialize("") != Ipopt::Solve_Succeeded) return result;  // "": read no options file
    Ipopt::SmartPtr<QpNlp> nlp = new QpNlp(problem);
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    switch (status) {
      case Ipopt::Solve_Succeeded:
      case Ipopt::Solved_To_Acceptable_Level: result.status = QpStatus::kOptimal; break;
      case Ipopt::Infeasible_Problem_Detected: result.status = QpStatus::kInfeasible; break;
      case Ipopt::Maximum_Iterations_Exceeded:
      case Ipopt::Maximum_CpuTime_Exceeded: result.status = QpStatus::kIterationLimit; break;
      default: result.status = QpStatus::kNumericalError; break;
    }
    result.x = nlp->x();
    result.objective = problem.Objective(result.x);
    if (IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
    result.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  IpoptOptions options_;
};

}  // namespace

std::unique_ptr<QpSolver> MakeIpoptSolver(const IpoptOptions& options) {
  return std::make_unique<IpoptQpSolver>(options);
}

}  // namespace tandem::control
