#include "mato/check/kinematics.hpp"

#include "mato/core/error.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::check {

CheckData::CheckData(const CheckModel& cm) : pin(cm.model), scratch_v(VecX::Zero(cm.model.nv)) {}

bool lands(const motion::Trajectory& trajectory, std::size_t k, int leg) {
  const auto l = static_cast<std::size_t>(leg);
  return k > 0 && trajectory.knots[k].contacts[l] && !trajectory.knots[k - 1].contacts[l];
}

Vec6 flight_base_velocity(const CheckModel& cm, CheckData& data, const motion::TrajectoryKnot& from,
                          const VecX& q, const VecX& v, double dt) {
  Vec6 h = model::centroidal_momentum(cm.model, data.pin, from.q, from.v);
  h.head<3>() += dt * cm.mass * cm.spec.gravity;
  const MatX& A = model::centroidal_momentum_matrix(cm.model, data.pin, q);
  const int nj = cm.model.nv - 6;
  return A.leftCols<6>().partialPivLu().solve(h - A.rightCols(nj) * v.tail(nj));
}

void compute_kinematics(const CheckModel& cm, CheckData& data,
                        const motion::Trajectory& trajectory) {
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
      const motion::TrajectoryKnot& before = trajectory.knots[k - 1];
      const double dt = knot.time - before.time;
      model::difference(m, before.q, knot.q, data.scratch_v);
      out.v_before = data.scratch_v / dt;
      if (motion::count(before.contacts) == 0) {
        out.v_before.head<6>() = flight_base_velocity(cm, data, before, knot.q, out.v_before, dt);
      }
    }
  }
}

}  // namespace mato::check
