#pragma once
// Contract: the fixed side of a check (Pinocchio's Model role): the robot's model under the
// motion's gravity, its limits and foot frames, the terrain and friction of the spec, and the
// bounds. Built once per (robot, spec); only read afterwards. CheckData (kinematics.hpp) is the
// per-trajectory workspace.
#include <array>

#include "mato/check/bounds.hpp"
#include "mato/model/model.hpp"
#include "mato/model/robot_config.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"

namespace mato::check {

struct CheckModel {
  model::Model model;                              // gravity = spec.gravity
  model::RobotConfig config;                       // limits, foot radius, joint names
  std::array<model::FrameIndex, kNumLegs> feet{};  // foot-sphere centre frames, leg order
  motion::MotionSpec spec;
  CheckBounds bounds;
  double mass = 0.0;    // kg
  double weight = 0.0;  // N, mass * kStandardGravity: the scale of every force bound
  // True when no knot of the spec's schedule has a contact. The planner then steps its flight
  // knots with the momentum-conserving step (base not semi-implicit Euler), so the base is
  // judged by momentum conservation instead of the Euler residual.
  bool contact_free = false;

  // URDF joint name of joint j (0..11, q/v order).
  const std::string& joint_name(int j) const;
};

// Throws mato::Error if the spec names another robot than `robot`.
CheckModel make_check_model(const model::Robot& robot, const motion::MotionSpec& spec,
                            const CheckBounds& bounds = {});

}  // namespace mato::check
