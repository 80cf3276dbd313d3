#include "mato/qp/workspace.hpp"

#include "mato/core/error.hpp"

namespace mato::qp {

Workspace::Workspace(int num_variables, int num_constraints)
    : n(num_variables), m(num_constraints) {
  ensure(n >= 0 && m >= 0, "qp::Workspace: negative size (n = {}, m = {})", n, m);
  const auto un = static_cast<std::size_t>(n);
  free_vars.assign(un, 0);
  reduced_of.assign(un, -1);
  L = MatX::Zero(n, n);
  Q = MatX::Zero(n, n);
  R = MatX::Zero(n, n);
  c = c_base = VecX::Zero(n);
  active_id.assign(un, -1);
  active_sign.assign(un, 0);
  active_equality.assign(un, 0);
  active_rhs = active_mult = VecX::Zero(n);
  state.assign(static_cast<std::size_t>(n + m), 0);
  x = x_reduced = x_previous = VecX::Zero(n);
  row_value = row_offset = row_norm = VecX::Zero(m);
  row_first.assign(static_cast<std::size_t>(m), 0);
  row_last.assign(static_cast<std::size_t>(m), -1);
  normal = transformed = projected = coefficients = dual_step = primal_step = scratch =
      VecX::Zero(n);
  gradient = VecX::Zero(n);
  guess.resize(n, m);
}

}  // namespace mato::qp
