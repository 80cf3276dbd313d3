#include "mato/motion/motion_spec.hpp"

#include "mato/core/error.hpp"
#include "time_grid.hpp"

namespace mato::motion {

int MotionSpec::knot_count() const {
  ensure(options.time_step > 0.0, "motion '{}': time_step must be positive", name);
  return static_cast<int>(detail::nearest_knot(duration, options.time_step)) + 1;
}

const char* tracking_term_name(TrackingTerm term) {
  switch (term) {
    case TrackingTerm::Com: return "com";
    case TrackingTerm::LinearMomentum: return "linear_momentum";
    case TrackingTerm::AngularMomentum: return "angular_momentum";
    case TrackingTerm::FeetSwing: return "feet_swing";
    case TrackingTerm::FeetStance: return "feet_stance";
    case TrackingTerm::BaseOrientation: return "base_orientation";
  }
  return "unknown";
}

WholeBodyTracking WholeBodyTracking::overridden_by(const WholeBodyTracking& overrides) const {
  WholeBodyTracking out = *this;
  for (std::size_t i = 0; i < out.weights.size(); ++i)
    if (overrides.weights[i]) out.weights[i] = overrides.weights[i];
  return out;
}

WholeBodyTracking MotionOptions::tracking_in_iteration(int iteration) const {
  return iteration == 1 ? wholebody_tracking.overridden_by(first_iteration_tracking)
                        : wholebody_tracking;
}

Quat quaternion_from_rpy(const Vec3& rpy) {
  return Quat(Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) *
              Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
              Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()));
}

}  // namespace mato::motion
