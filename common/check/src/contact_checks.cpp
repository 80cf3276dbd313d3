#include "mato/check/contact_checks.hpp"

#include <cmath>

namespace mato::check {

ContactResults check_contacts(const CheckModel& cm, const CheckData& data,
                              const motion::Trajectory& trajectory) {
  ContactResults out;
  const CheckBounds& b = cm.bounds;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    const auto name = motion::leg_name(leg);
    Vec3 first = Vec3::Zero();  // the current stance's first foot position
    for (std::size_t k = 0; k < trajectory.size(); ++k) {
      const motion::TrajectoryKnot& knot = trajectory.knots[k];
      const KnotKinematics& kin = data.knots[k];
      const SurfaceDistance& surface = kin.surface[l];
      const int ik = static_cast<int>(k);
      const Vec3 p = kin.feet.col(leg);
      if (!knot.contacts[l]) {
        // A knot's flags describe the interval that starts there, its state ends the one
        // before: the first swing knot holds the lift-off point, which ends the stance (judged
        // with the stance band), not a swing foot.
        const bool lifts_off = k > 0 && trajectory.knots[k - 1].contacts[l];
        if (lifts_off) {
          out.distance.consider(std::abs(surface.distance), b.stance_distance, ik, knot.time, name);
        } else if (surface.supported) {
          out.swing.consider(surface.distance, b.swing_clearance, ik, knot.time, name);
        }
        continue;
      }
      const bool starts = k == 0 || !trajectory.knots[k - 1].contacts[l];
      if (starts) first = p;
      // |inf| for an unsupported stance foot: a violation by construction.
      out.speed.consider(kin.foot_velocity.col(leg).norm(), b.stance_speed, ik, knot.time, name);
      out.distance.consider(std::abs(surface.distance), b.stance_distance, ik, knot.time, name);
      out.drift.consider((p - first).norm(), b.stance_drift, ik, knot.time, name);
      if (starts && k > 0) {
        out.landing.consider(std::abs(surface.distance), b.landing_distance, ik, knot.time, name);
      }
    }
  }
  return out;
}

}  // namespace mato::check
