#include "mato/check/force_checks.hpp"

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
  return out;
}

}  // namespace mato::check
