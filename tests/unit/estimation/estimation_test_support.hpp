#pragma once
// Shared by the estimation tests: the shipped Mini Cheetah, its standing joints, inverse
// kinematics of the legs (Newton on LegKinematics), and a synthetic base motion with the feet
// fixed on the ground whose every signal is known exactly.
#include <cmath>
#include <numbers>

#include "mato/estimation/leg_kinematics.hpp"
#include "mato/estimation/state_estimator.hpp"
#include "mato/model/center_of_mass.hpp"
#include "mato/model/urdf_loader.hpp"

namespace mato::estimation::test {

inline const model::Robot& mini_cheetah() {
  static const model::Robot robot = model::load_robot(MATO_DEPLOY_DIR "/robots/mini_cheetah.yaml");
  return robot;
}

inline JointVector standing_joints() {
  JointVector q;
  for (int j = 0; j < kNumJoints; ++j)
    q[j] = mini_cheetah().config.standing_joints[static_cast<std::size_t>(j)];
  return q;
}

// Joint angles putting every foot at `feet` (base frame), from `q` (Newton, per leg).
inline JointVector solve_legs(LegKinematics& kinematics, const std::array<Vec3, kNumLegs>& feet,
                              JointVector q) {
  for (int iteration = 0; iteration < 50; ++iteration) {
    kinematics.update(q);
    double worst = 0.0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 error = feet[static_cast<std::size_t>(leg)] - kinematics.foot(leg);
      worst = std::max(worst, error.norm());
      q.segment<3>(3 * leg) += kinematics.jacobian(leg).lu().solve(error);
    }
    if (worst < 1e-13) break;
  }
  kinematics.update(q);
  return q;
}

// A base swaying in all six directions above four fixed feet, for `t` in seconds.
struct SwayingBase {
  Vec3 p0 = Vec3(0.0, 0.0, 0.27);
  double w = 2.0 * std::numbers::pi;  // 1 Hz

  Vec3 position(double t) const {
    return p0 +
           Vec3(0.03 * std::sin(w * t), 0.02 * std::sin(1.3 * w * t), 0.03 * std::sin(0.8 * w * t));
  }
  Vec3 velocity(double t) const {
    return Vec3(0.03 * w * std::cos(w * t), 0.02 * 1.3 * w * std::cos(1.3 * w * t),
                0.03 * 0.8 * w * std::cos(0.8 * w * t));
  }
  Vec3 acceleration(double t) const {
    return -Vec3(0.03 * w * w * std::sin(w * t), 0.02 * 1.69 * w * w * std::sin(1.3 * w * t),
                 0.03 * 0.64 * w * w * std::sin(0.8 * w * t));
  }
  Quat orientation(double t) const {
    const double roll = 0.05 * std::sin(w * t), pitch = 0.08 * std::sin(1.1 * w * t),
                 yaw = 0.1 * std::sin(0.7 * w * t);
    return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                Eigen::AngleAxisd(roll, Vec3::UnitX()));
  }
  // World angular velocity from dR/dt R^T by central differences (h = 1e-6: error ~1e-10).
  Vec3 angular_velocity(double t) const {
    const double h = 1e-6;
    const Mat3 dR =
        (orientation(t + h).toRotationMatrix() - orientation(t - h).toRotationMatrix()) / (2 * h);
    const Mat3 W = dR * orientation(t).toRotationMatrix().transpose();
    return Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2.0;
  }
};

}  // namespace mato::estimation::test
