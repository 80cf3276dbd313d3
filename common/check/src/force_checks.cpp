#include "mato/check/force_checks.hpp"

#include <string_view>

#include <fmt/format.h>

namespace mato::check {

double cone_excess(const Vec3& f, const Vec3& n, double mu) {
  const double fn = f.dot(n);
  return (f - fn * n).norm() - mu * fn;
}

ForceResults check_forces(const CheckModel& cm, const CheckData& data,
                          const motion::Trajectory& trajectory) {
  ForceResults out;
  const double mu = cm.spec.options.friction;
  for (std::size_t k = 0; k + 1 < trajectory.size(); ++k) {
    const motion::TrajectoryKnot& knot = trajectory.knots[k];
    const int ik = static_cast<int>(k);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto l = static_cast<std::size_t>(leg);
      const Vec3 f = knot.forces.col(leg);
      const auto name = motion::leg_name(leg);
      if (!knot.contacts[l]) {
        out.liftoff.consider(f.norm(), cm.bounds.liftoff_fraction * cm.weight, ik, knot.time, name);
        continue;
      }
      const Vec3& n = data.knots[k].surface[l].normal;
      out.cone.consider(cone_excess(f, n, mu), cm.bounds.cone_fraction * cm.weight, ik, knot.time,
                        name);
      out.normal.consider(f.dot(n), -cm.bounds.normal_fraction * cm.weight, ik, knot.time, name);
    }
  }
  check_force_steps(cm, trajectory, out.step);
  return out;
}

void check_force_steps(const CheckModel& cm, const motion::Trajectory& trajectory,
                       CheckResult& out) {
  const double rate = cm.spec.options.force_rate.value_or(0.0);
  const double bound = rate * cm.spec.options.time_step + cm.bounds.force_step_fraction * cm.weight;
  // Without a rate: the worst step, for the note.
  double worst = 0.0;
  int worst_knot = -1;
  std::string_view worst_leg;
  // Knot k's stored forces hold over [k, k+1): steps between k-1 and k for k <= n-2.
  for (std::size_t k = 1; k + 1 < trajectory.size(); ++k) {
    const motion::TrajectoryKnot& before = trajectory.knots[k - 1];
    const motion::TrajectoryKnot& now = trajectory.knots[k];
    bool landing = false;
    for (std::size_t l = 0; l < now.contacts.size(); ++l)
      landing = landing || (now.contacts[l] && !before.contacts[l]);
    if (landing) continue;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto l = static_cast<std::size_t>(leg);
      if (!before.contacts[l]) continue;
      const Vec3 next = now.contacts[l] ? Vec3(now.forces.col(leg)) : Vec3::Zero();
      const double step = (next - before.forces.col(leg)).cwiseAbs().maxCoeff();
      const auto name = motion::leg_name(leg);
      if (rate > 0.0) {
        out.consider(step, bound, static_cast<int>(k), now.time, name);
      } else if (step > worst) {
        worst = step;
        worst_knot = static_cast<int>(k);
        worst_leg = name;
      }
    }
  }
  if (rate <= 0.0) {
    out.note = worst_knot < 0 ? "no force_rate in the spec"
                              : fmt::format("no force_rate: worst {:.4g} N, knot {} {}", worst,
                                            worst_knot, worst_leg);
  }
}

}  // namespace mato::check
