#include "mato/check/kinematics.hpp"

#include "mato/core/error.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::check {

CheckData::CheckData(const CheckModel& cm) : pin(cm.model), scratch_v(VecX::Zero(cm.model.nv)) {}

bool lands(const motion::Trajectory& trajectory, std::size_t k, int leg) {
  const auto l = static_cast<std::size_t>(leg);
  return k > 0 && trajectory.knots[k].contacts[l] && !trajectory.knots[k - 1].contacts[l];
}

void compute_kinematics(const CheckModel& cm, CheckData& data, const motion::Trajectory& trajectory) {
  ensure(trajectory.size() >= 2, "check: plan '{}' has {} knots, needs at least 2",
         trajectory.motion, trajectory.size());
  motion::check_trajectory(trajectory, model::kQuaternionTolerance);
  const model::Model& m = cm.model;
  data.knots.assign(trajectory.size(), KnotKinematics{});
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const motion::TrajectoryKnot& knot = trajectory.knots[k];
    KnotKinematics& out = data.knots[k];
    model::forward_kinematics(m, data.pin, knot.q, knot.v);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const model::FrameIndex f = cm.feet[static_cast<std::size_t>(leg)];
      out.feet.col(leg) = model::frame_placement(m, data.pin, f).translation;
      out.foot_velocity.col(leg) = model::frame_velocity(m, data.pin, f).linear;
      out.surface[static_cast<std::size_t>(leg)] =
          sphere_distance(cm.spec.terrain, out.feet.col(leg), cm.config.foot_radius);
      out.touchdown = out.touchdown || lands(trajectory, k, leg);
    }
    if (out.touchdown) {
      const double dt = knot.time - trajectory.knots[k - 1].time;
      model::difference(m, trajectory.knots[k - 1].q, knot.q, data.scratch_v);
      out.v_before = data.scratch_v / dt;
    }
  }
}

}  // namespace mato::check
