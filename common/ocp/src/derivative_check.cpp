#include "mato/ocp/derivative_check.hpp"

#include "mato/core/error.hpp"

namespace mato::ocp {

namespace {

DerivativeError compare(const MatX& analytic, const MatX& fd) {
  if (fd.size() == 0) return {};
  const double abs = (analytic - fd).lpNorm<Eigen::Infinity>();
  return {abs, abs / std::max(1.0, fd.lpNorm<Eigen::Infinity>())};
}

// Central differences of f (a vector function of (x, u)) along the tangent of x and along u.
template <typename F>
void central_differences(const State& state, const ConstVecRef& x, const ConstVecRef& u, double h,
                         F&& f, MatX& fd_x, MatX& fd_u) {
  VecX dx = VecX::Zero(state.ndx());
  VecX xp(state.nx()), xm(state.nx());
  for (int i = 0; i < state.ndx(); ++i) {
    dx[i] = h;
    state.integrate(x, dx, xp);
    dx[i] = -h;
    state.integrate(x, dx, xm);
    dx[i] = 0.0;
    fd_x.col(i) = (f(xp, u) - f(xm, u)) / (2.0 * h);
  }
  VecX up = u, um = u;
  for (Eigen::Index j = 0; j < u.size(); ++j) {
    up[j] += h;
    um[j] -= h;
    fd_u.col(j) = (f(x, up) - f(x, um)) / (2.0 * h);
    up[j] = um[j] = u[j];
  }
}

void check_point(const State& state, const ConstVecRef& x) {
  ensure(x.size() == state.nx(), "derivative check: x has {} entries, the state {}", x.size(),
         state.nx());
}

}  // namespace

DerivativeCheck check_residual_jacobian(const Residual& residual, ResidualData& data,
                                        const State& state, const ConstVecRef& x,
                                        const ConstVecRef& u, const SharedUpdate& update,
                                        double step) {
  check_point(state, x);
  ensure(state.ndx() == residual.ndx() && u.size() == residual.nu(),
         "check_residual_jacobian: a residual for ndx {}, nu {} at a point with ndx {}, nu {}",
         residual.ndx(), residual.nu(), state.ndx(), u.size());
  auto r_at = [&](const ConstVecRef& xi, const ConstVecRef& ui) -> VecX {
    if (update) update(xi, ui, false);
    residual.calc(data, xi, ui);
    return data.r;
  };
  MatX fd_x(residual.nr(), state.ndx()), fd_u(residual.nr(), u.size());
  central_differences(state, x, u, step, r_at, fd_x, fd_u);

  if (update) update(x, u, true);
  residual.calc_diff(data, x, u);
  MatX Rx = MatX::Zero(residual.nr(), state.ndx());
  Rx.middleCols(residual.x_columns().offset, residual.x_columns().size) = data.Rx;
  MatX Ru = MatX::Zero(residual.nr(), u.size());
  if (residual.uses_u()) Ru = data.Ru;
  return {compare(Rx, fd_x), compare(Ru, fd_u)};
}

DerivativeCheck check_cost_gradient(const CostSum& costs, CostSumData& data, const State& state,
                                    const ConstVecRef& x, const ConstVecRef& u,
                                    const SharedUpdate& update, double step) {
  check_point(state, x);
  ensure(state.ndx() == costs.ndx() && u.size() == costs.nu(),
         "check_cost_gradient: a cost for ndx {}, nu {} at a point with ndx {}, nu {}", costs.ndx(),
         costs.nu(), state.ndx(), u.size());
  auto l_at = [&](const ConstVecRef& xi, const ConstVecRef& ui) -> VecX {
    if (update) update(xi, ui, false);
    return VecX::Constant(1, costs.calc(data, xi, ui));
  };
  MatX fd_x(1, state.ndx()), fd_u(1, u.size());
  central_differences(state, x, u, step, l_at, fd_x, fd_u);

  if (update) update(x, u, true);
  ActionData out(state.nx(), state.ndx(), costs.nu());
  costs.calc_diff(data, x, u, out);
  return {compare(out.Lx.transpose(), fd_x), compare(out.Lu.transpose(), fd_u)};
}

DerivativeCheck check_constraint_jacobian(const ConstraintSet& constraints, ConstraintSetData& data,
                                          const State& state, const ConstVecRef& x,
                                          const ConstVecRef& u, const SharedUpdate& update,
                                          double step) {
  check_point(state, x);
  ensure(state.ndx() == constraints.ndx() && u.size() == constraints.nu(),
         "check_constraint_jacobian: a set for ndx {}, nu {} at a point with ndx {}, nu {}",
         constraints.ndx(), constraints.nu(), state.ndx(), u.size());
  auto g_at = [&](const ConstVecRef& xi, const ConstVecRef& ui) -> VecX {
    if (update) update(xi, ui, false);
    constraints.calc(data, xi, ui);
    return data.g;
  };
  MatX fd_x(constraints.size(), state.ndx()), fd_u(constraints.size(), u.size());
  central_differences(state, x, u, step, g_at, fd_x, fd_u);

  if (update) update(x, u, true);
  constraints.calc_diff(data, x, u);
  return {compare(data.Gx, fd_x), compare(data.Gu, fd_u)};
}

}  // namespace mato::ocp
