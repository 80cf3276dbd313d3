#include "mato/sim/spawn.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "mato/model/configuration.hpp"
#include "mato/model/data.hpp"
#include "mato/model/jacobian.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::sim {

void solve_feet(const model::Robot& robot, VecX& q,
                const Eigen::Matrix<double, 3, kNumLegs>& foot_centers) {
  const model::Model& model = robot.model;
  model::Data data(model);
  MatX jacobian = MatX::Zero(3, model.nv);
  constexpr int kMaxIterations = 100;
  constexpr double kTolerance = 1e-10;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const model::FrameIndex foot = robot.foot_frames[leg];
    std::array<int, kJointsPerLeg> iq{}, iv{};
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const model::BodyIndex body = model.body_of_joint(robot.config.legs[leg].joints[k]);
      iq[k] = model.idx_q[body];
      iv[k] = model.idx_v[body];
    }
    double residual = 0.0;
    for (int it = 0; it < kMaxIterations; ++it) {
      model::forward_kinematics(model, data, q);
      const Vec3 error =
          foot_centers.col(leg) - model::frame_placement(model, data, foot).translation;
      residual = error.norm();
      if (residual < kTolerance) break;
      model::frame_point_jacobian(model, data, foot, jacobian);
      Mat3 j_leg;
      for (int k = 0; k < kJointsPerLeg; ++k) j_leg.col(k) = jacobian.col(iv[k]);
      // Damped least squares: a straight leg (singular Jacobian) still takes a finite step.
      const double damping = 1e-6;
      const Vec3 step = (j_leg.transpose() * j_leg + damping * Mat3::Identity())
                            .ldlt()
                            .solve(j_leg.transpose() * error);
      for (int k = 0; k < kJointsPerLeg; ++k) q[iq[k]] += std::clamp(step[k], -0.5, 0.5);
    }
    ensure(residual < 1e-6,
           "spawn: the foothold of leg {} is out of reach (foot centre misses it by {:.4g} m)",
           robot.config.legs[leg].name, residual);
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const double angle = q[iq[k]];
      ensure(
          angle >= model.lower_position_limit[iq[k]] - 1e-9 &&
              angle <= model.upper_position_limit[iq[k]] + 1e-9,
          "spawn: reaching the foothold of leg {} needs joint '{}' at {:.4f} rad, outside its limits [{}, {}]",
          robot.config.legs[leg].name, robot.config.legs[leg].joints[k], angle,
          model.lower_position_limit[iq[k]], model.upper_position_limit[iq[k]]);
    }
  }
}

SpawnState spawn_state(const model::Robot& robot, const motion::MotionSpec& spec,
                       const SpawnOptions& options) {
  const model::Model& model = robot.model;
  ensure(std::isfinite(options.drop_height) && options.drop_height >= 0.0,
         "spawn: drop_height must be >= 0, got {}", options.drop_height);
  const motion::Pose& initial = spec.initial;
  ensure(initial.position.has_value() && initial.rpy.has_value(),
         "spawn: motion '{}' has no initial base position and orientation", spec.name);
  SpawnState out;
  out.q = model::neutral(model);
  out.v = VecX::Zero(model.nv);
  out.q.head<3>() = *initial.position;
  out.q.segment<4>(3) = motion::quaternion_from_rpy(*initial.rpy).coeffs();
  const std::vector<std::string> order = robot.config.joint_order();
  for (int j = 0; j < kNumJoints; ++j) {
    const model::BodyIndex body = model.body_of_joint(order[static_cast<std::size_t>(j)]);
    out.q[model.idx_q[body]] = initial.joints
                                   ? (*initial.joints)[j]
                                   : robot.config.standing_joints[static_cast<std::size_t>(j)];
  }
  if (!initial.joints && initial.feet) {
    Eigen::Matrix<double, 3, kNumLegs> centers;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 foothold = initial.feet->col(leg);
      centers.col(leg) =
          foothold + robot.config.foot_radius * spec.terrain.normal(foothold.x(), foothold.y());
    }
    solve_feet(robot, out.q, centers);
  }
  if (initial.linear_velocity) out.v.head<3>() = *initial.linear_velocity;
  if (initial.angular_velocity) out.v.segment<3>(3) = *initial.angular_velocity;
  if (options.mode == SpawnMode::InAir) out.q[2] += options.drop_height;
  return out;
}

}  // namespace mato::sim
