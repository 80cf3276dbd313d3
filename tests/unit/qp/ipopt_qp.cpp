#include "ipopt_qp.hpp"

#include <cmath>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

namespace mato::qp::testing {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt reads |bound| >= 1e19 as infinite.
constexpr double kIpoptInfinity = 1e20;

double to_ipopt(double bound) {
  if (std::isinf(bound)) return bound > 0 ? kIpoptInfinity : -kIpoptInfinity;
  return bound;
}

class DenseQp final : public Ipopt::TNLP {
 public:
  DenseQp(const Problem& problem, IpoptOutcome& outcome) : p_(problem), out_(outcome) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = p_.num_variables();
    m = p_.num_constraints();
    nnz_jac_g = n * m;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = to_ipopt(p_.x_min[j]);
      x_u[j] = to_ipopt(p_.x_max[j]);
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = to_ipopt(p_.l[i]);
      g_u[i] = to_ipopt(p_.u[i]);
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index j = 0; j < n; ++j) x[j] = 0.0;
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& value) override {
    value = p_.objective(Eigen::Map<const VecX>(x, n));
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    Eigen::Map<VecX>(grad, n) = p_.P * Eigen::Map<const VecX>(x, n) + p_.q;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    if (m > 0) Eigen::Map<VecX>(g, m) = p_.C * Eigen::Map<const VecX>(x, n);
    return true;
  }

  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* rows, Index* cols,
                  Number* values) override {
    Index k = 0;
    for (Index i = 0; i < m; ++i) {
      for (Index j = 0; j < n; ++j, ++k) {
        if (values == nullptr) {
          rows[k] = i;
          cols[k] = j;
        } else {
          values[k] = p_.C(i, j);
        }
      }
    }
    return true;
  }

  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    Index k = 0;
    for (Index i = 0; i < n; ++i) {
      for (Index j = 0; j <= i; ++j, ++k) {
        if (values == nullptr) {
          rows[k] = i;
          cols[k] = j;
        } else {
          values[k] = obj_factor * p_.P(i, j);
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_l,
                         const Number* z_u, Index m, const Number*, const Number* lambda,
                         Number objective, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    out_.x = Eigen::Map<const VecX>(x, n);
    // Ipopt's stationarity: grad f + J' lambda - z_L + z_U = 0.
    out_.z = Eigen::Map<const VecX>(z_u, n) - Eigen::Map<const VecX>(z_l, n);
    out_.y = m > 0 ? VecX(Eigen::Map<const VecX>(lambda, m)) : VecX();
    out_.objective = objective;
  }

 private:
  const Problem& p_;
  IpoptOutcome& out_;
};

}  // namespace

IpoptOutcome solve_with_ipopt(const Problem& problem, double tolerance) {
  IpoptOutcome outcome;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", tolerance);
  app->Options()->SetNumericValue("dual_inf_tol", tolerance);
  app->Options()->SetNumericValue("compl_inf_tol", tolerance);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  app->Options()->SetStringValue("honor_original_bounds", "yes");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetIntegerValue("max_iter", 3000);
  if (app->Initialize() != Ipopt::Solve_Succeeded) return outcome;
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = new DenseQp(problem, outcome);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  outcome.return_code = static_cast<int>(status);
  const bool solved =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  outcome.verdict = solved ? IpoptOutcome::Verdict::Solved
                    : status == Ipopt::Infeasible_Problem_Detected
                        ? IpoptOutcome::Verdict::Infeasible
                        : IpoptOutcome::Verdict::Other;
  return outcome;
}

}  // namespace mato::qp::testing
