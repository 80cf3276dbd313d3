#include "ipopt_adapter.hpp"

#include <algorithm>
#include <cmath>

namespace mato::centroidal::detail {
namespace {

// Ipopt reads bounds beyond +-1e19 as absent.
constexpr double kIpoptInfinity = 2e19;
double finite_or_infinite(double bound) {
  return std::clamp(bound, -kIpoptInfinity, kIpoptInfinity);
}

}  // namespace

IpoptAdapter::IpoptAdapter(const CentroidalNlp& nlp, VecX x0, const WarmStart* duals,
                           double max_wall_time, std::function<bool()> keep_going)
    : nlp_(nlp), x0_(std::move(x0)), duals_(duals), max_wall_time_(max_wall_time),
      keep_going_(std::move(keep_going)), start_(std::chrono::steady_clock::now()) {
  point.x = x0_;
}

bool IpoptAdapter::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                                IndexStyleEnum& style) {
  n = nlp_.num_variables();
  m = nlp_.num_constraints();
  nnz_jac_g = static_cast<Index>(nlp_.jacobian_rows().size());
  nnz_h_lag = static_cast<Index>(nlp_.hessian_rows().size());
  style = C_STYLE;
  return true;
}

bool IpoptAdapter::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                                   Number* g_u) {
  for (Index i = 0; i < n; ++i) {
    x_l[i] = finite_or_infinite(nlp_.variable_lower()[i]);
    x_u[i] = finite_or_infinite(nlp_.variable_upper()[i]);
  }
  for (Index i = 0; i < m; ++i) {
    g_l[i] = finite_or_infinite(nlp_.constraint_lower()[i]);
    g_u[i] = finite_or_infinite(nlp_.constraint_upper()[i]);
  }
  return true;
}

// Variables in the NLP's units; then, as Ipopt's gradient-based scaling does, rows and the
// objective scaled down where their largest derivative at the start exceeds 100.
bool IpoptAdapter::get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n,
                                          Number* x_scaling, bool& use_g_scaling, Index m,
                                          Number* g_scaling) {
  constexpr double kMaxGradient = 100.0;
  const VecX& scale = nlp_.variable_scale();
  use_x_scaling = true;
  for (Index i = 0; i < n; ++i) x_scaling[i] = 1.0 / scale[i];
  VecX gradient(n);
  nlp_.objective_gradient(x0_.data(), gradient.data());
  const double largest = (gradient.cwiseProduct(scale)).cwiseAbs().maxCoeff();
  obj_scaling = largest > kMaxGradient ? kMaxGradient / largest : 1.0;
  use_g_scaling = true;
  VecX values(static_cast<Eigen::Index>(nlp_.jacobian_rows().size()));
  nlp_.jacobian_values(x0_.data(), values.data());
  std::fill(g_scaling, g_scaling + m, 0.0);
  for (Eigen::Index k = 0; k < values.size(); ++k) {
    const int row = nlp_.jacobian_rows()[static_cast<std::size_t>(k)];
    const int col = nlp_.jacobian_cols()[static_cast<std::size_t>(k)];
    g_scaling[row] = std::max(g_scaling[row], std::abs(values[k]) * scale[col]);
  }
  for (Index j = 0; j < m; ++j)
    g_scaling[j] = g_scaling[j] > kMaxGradient ? kMaxGradient / g_scaling[j] : 1.0;
  return true;
}

bool IpoptAdapter::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L,
                                      Number* z_U, Index m, bool init_lambda, Number* lambda) {
  if (init_x) std::copy(x0_.data(), x0_.data() + n, x);
  if (init_z || init_lambda) {
    if (duals_ == nullptr) return false;  // Ipopt asks only when told to warm-start
    if (init_z) {
      std::copy(duals_->z_lower.data(), duals_->z_lower.data() + n, z_L);
      std::copy(duals_->z_upper.data(), duals_->z_upper.data() + n, z_U);
    }
    if (init_lambda) std::copy(duals_->lambda.data(), duals_->lambda.data() + m, lambda);
  }
  return true;
}

bool IpoptAdapter::eval_f(Index, const Number* x, bool, Number& obj_value) {
  obj_value = nlp_.objective(x);
  return std::isfinite(obj_value);
}

bool IpoptAdapter::eval_grad_f(Index, const Number* x, bool, Number* grad_f) {
  nlp_.objective_gradient(x, grad_f);
  return true;
}

bool IpoptAdapter::eval_g(Index, const Number* x, bool, Index, Number* g) {
  return nlp_.constraints(x, g);
}

bool IpoptAdapter::eval_jac_g(Index, const Number* x, bool, Index, Index nele_jac, Index* iRow,
                              Index* jCol, Number* values) {
  if (values == nullptr) {
    std::copy(nlp_.jacobian_rows().begin(), nlp_.jacobian_rows().end(), iRow);
    std::copy(nlp_.jacobian_cols().begin(), nlp_.jacobian_cols().end(), jCol);
    return static_cast<std::size_t>(nele_jac) == nlp_.jacobian_rows().size();
  }
  nlp_.jacobian_values(x, values);
  return true;
}

bool IpoptAdapter::eval_h(Index, const Number* x, bool, Number obj_factor, Index,
                          const Number* lambda, bool, Index nele_hess, Index* iRow, Index* jCol,
                          Number* values) {
  if (values == nullptr) {
    std::copy(nlp_.hessian_rows().begin(), nlp_.hessian_rows().end(), iRow);
    std::copy(nlp_.hessian_cols().begin(), nlp_.hessian_cols().end(), jCol);
    return static_cast<std::size_t>(nele_hess) == nlp_.hessian_rows().size();
  }
  nlp_.hessian_values(x, obj_factor, lambda, values);
  return true;
}

void IpoptAdapter::finalize_solution(Ipopt::SolverReturn, Index n, const Number* x,
                                     const Number* z_L, const Number* z_U, Index m, const Number*,
                                     const Number* lambda, Number obj_value,
                                     const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  point.x = Eigen::Map<const VecX>(x, n);
  point.z_lower = Eigen::Map<const VecX>(z_L, n);
  point.z_upper = Eigen::Map<const VecX>(z_U, n);
  point.lambda = Eigen::Map<const VecX>(lambda, m);
  objective = obj_value;
}

bool IpoptAdapter::intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number,
                                         Number, Number, Number, Number, Number, Index,
                                         const Ipopt::IpoptData*,
                                         Ipopt::IpoptCalculatedQuantities*) {
  iterations = iter;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  wall_time_exceeded = elapsed > max_wall_time_;
  cancelled = keep_going_ && !keep_going_();
  return !wall_time_exceeded && !cancelled;
}

}  // namespace mato::centroidal::detail
