#include "kkt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace mato::qp::testing {
namespace {

// Contributions of one constraint with value v in [lower, upper] and multiplier w.
void add_constraint(double v, double lower, double upper, double w, KktResiduals& r) {
  r.primal = std::max({r.primal, lower - v, v - upper});
  if (w > 0.0) {
    if (!std::isfinite(upper)) r.dual_sign = std::max(r.dual_sign, w);
    else r.complementarity = std::max(r.complementarity, w * std::abs(upper - v));
  } else if (w < 0.0) {
    if (!std::isfinite(lower)) r.dual_sign = std::max(r.dual_sign, -w);
    else r.complementarity = std::max(r.complementarity, -w * std::abs(v - lower));
  }
}

double support_term(double w, double lower, double upper) {
  if (w > 0.0) return std::isfinite(upper) ? w * upper : std::numeric_limits<double>::infinity();
  if (w < 0.0) return std::isfinite(lower) ? w * lower : std::numeric_limits<double>::infinity();
  return 0.0;
}

}  // namespace

double KktResiduals::max() const {
  return std::max({stationarity, primal, dual_sign, complementarity});
}

KktResiduals kkt_residuals(const Problem& p, const VecX& x, const VecX& y, const VecX& z) {
  KktResiduals r;
  VecX g = p.P * x + p.q + z;
  if (p.num_constraints() > 0) g += p.C.transpose() * y;
  r.stationarity = g.lpNorm<Eigen::Infinity>();
  const VecX cx = p.num_constraints() > 0 ? VecX(p.C * x) : VecX();
  for (int i = 0; i < p.num_constraints(); ++i) add_constraint(cx[i], p.l[i], p.u[i], y[i], r);
  for (int j = 0; j < p.num_variables(); ++j) add_constraint(x[j], p.x_min[j], p.x_max[j], z[j], r);
  return r;
}

FarkasCheck farkas_check(const Problem& p, const VecX& y, const VecX& z) {
  const double scale =
      std::max(y.size() > 0 ? y.lpNorm<Eigen::Infinity>() : 0.0, z.lpNorm<Eigen::Infinity>());
  FarkasCheck f;
  if (!(scale > 0.0)) {
    f.stationarity = f.support = std::numeric_limits<double>::infinity();
    return f;
  }
  VecX residual = z;
  if (p.num_constraints() > 0) residual += p.C.transpose() * y;
  f.stationarity = residual.lpNorm<Eigen::Infinity>() / scale;
  double support = 0.0;
  for (int i = 0; i < p.num_constraints(); ++i) support += support_term(y[i], p.l[i], p.u[i]);
  for (int j = 0; j < p.num_variables(); ++j) support += support_term(z[j], p.x_min[j], p.x_max[j]);
  f.support = support / scale;
  return f;
}

void solve_kkt_system(const Problem& p, VecX& x, VecX& y) {
  const int n = p.num_variables(), m = p.num_constraints();
  MatX k = MatX::Zero(n + m, n + m);
  k.topLeftCorner(n, n) = p.P;
  k.topRightCorner(n, m) = p.C.transpose();
  k.bottomLeftCorner(m, n) = p.C;
  VecX rhs(n + m);
  rhs << -p.q, p.l;
  const VecX solution = Eigen::FullPivLU<MatX>(k).solve(rhs);
  x = solution.head(n);
  y = solution.tail(m);
}

}  // namespace mato::qp::testing
