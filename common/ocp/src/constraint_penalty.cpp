#include "mato/ocp/constraint_penalty.hpp"

#include <algorithm>
#include <cmath>

namespace mato::ocp {

double penalty_value(const ConstVecRef& g, std::span<const ConstraintKind> kinds,
                     const ConstraintMultipliers& mu) {
  const double rho = mu.penalty;
  double sum = 0.0;
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    const double gi = g[i], l = mu.lambda[i];
    const ConstraintKind kind = kinds[static_cast<std::size_t>(i)];
    if (kind == ConstraintKind::Proximal) {
      sum += 0.5 * mu.proximal_penalty * gi * gi;
    } else if (kind == ConstraintKind::Equality) {
      sum += l * gi + 0.5 * rho * gi * gi;
    } else {
      const double s = std::max(0.0, l + rho * gi);
      sum += (s * s - l * l) / (2.0 * rho);
    }
  }
  return sum;
}

void add_penalty_derivatives(const ConstVecRef& g, const Eigen::Ref<const MatX>& Gx,
                             const Eigen::Ref<const MatX>& Gu,
                             std::span<const ConstraintKind> kinds, const ConstraintMultipliers& mu,
                             ActionData& out) {
  const double rho = mu.penalty;
  const bool has_u = Gu.cols() > 0;
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    const double gi = g[i], l = mu.lambda[i];
    const ConstraintKind kind = kinds[static_cast<std::size_t>(i)];
    const double r = kind == ConstraintKind::Proximal ? mu.proximal_penalty : rho;
    const double s = kind == ConstraintKind::Proximal   ? r * gi
                     : kind == ConstraintKind::Equality ? l + r * gi
                                                        : std::max(0.0, l + r * gi);
    // An inequality with lambda + rho g <= 0 is inactive: its term is flat there.
    if (s == 0.0 && kind == ConstraintKind::Inequality) continue;
    const auto gx = Gx.row(i);
    out.Lx.noalias() += s * gx.transpose();
    out.Lxx.noalias() += r * (gx.transpose() * gx);
    if (has_u) {
      const auto gu = Gu.row(i);
      out.Lu.noalias() += s * gu.transpose();
      out.Luu.noalias() += r * (gu.transpose() * gu);
      out.Lxu.noalias() += r * (gx.transpose() * gu);
    }
  }
}

std::vector<double> group_violations(const ConstVecRef& g,
                                     const std::vector<ConstraintGroup>& groups) {
  std::vector<double> out;
  out.reserve(groups.size());
  for (const ConstraintGroup& group : groups) {
    double worst = 0.0;
    for (int i = group.offset; i < group.offset + group.size; ++i) {
      const double gi = g[i];
      worst = std::max(worst,
                       group.kind == ConstraintKind::Inequality ? std::max(0.0, gi) : std::abs(gi));
    }
    out.push_back(worst);
  }
  return out;
}

void update_multipliers(const ConstVecRef& g, std::span<const ConstraintKind> kinds,
                        ConstraintMultipliers& mu) {
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    const double next = mu.lambda[i] + mu.penalty * g[i];
    switch (kinds[static_cast<std::size_t>(i)]) {
      case ConstraintKind::Equality: mu.lambda[i] = next; break;
      case ConstraintKind::Inequality: mu.lambda[i] = std::max(0.0, next); break;
      case ConstraintKind::Proximal: mu.lambda[i] = 0.0; break;
    }
  }
}

}  // namespace mato::ocp
