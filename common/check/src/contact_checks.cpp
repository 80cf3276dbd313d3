#include "mato/check/contact_checks.hpp"

#include <cmath>
#include <limits>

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
      // A stance or landing foot needs terrain under it: |inf| otherwise, a violation.
      const double on_surface =
          surface.supported ? std::abs(surface.distance) : std::numeric_limits<double>::infinity();
      if (!knot.contacts[l]) {
        // A knot's flags describe the interval that starts there, its state ends the one
        // before: the first swing knot holds the lift-off point, which ends the stance (judged
        // with the stance band), not a swing foot.
        const bool lifts_off = k > 0 && trajectory.knots[k - 1].contacts[l];
        if (lifts_off) {
          out.distance.consider(on_surface, b.stance_distance, ik, knot.time, name);
        } else if (std::isfinite(surface.distance)) {
          // Over a gap too: a swing foot can clip its rim.
          out.swing.consider(surface.distance, b.swing_clearance, ik, knot.time, name);
        }
        continue;
      }
      const bool starts = k == 0 || !trajectory.knots[k - 1].contacts[l];
      if (starts) first = p;
      out.speed.consider(kin.foot_velocity.col(leg).norm(), b.stance_speed, ik, knot.time, name);
      out.distance.consider(on_surface, b.stance_distance, ik, knot.time, name);
      out.drift.consider((p - first).norm(), b.stance_drift, ik, knot.time, name);
      if (starts && k > 0) {
        out.landing.consider(on_surface, b.landing_distance, ik, knot.time, name);
      }
    }
  }
  return out;
}

}  // namespace mato::check
