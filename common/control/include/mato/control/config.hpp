#pragma once
// Configuration of mato::control: which controller, its settings, touchdown handling and the
// supervisor, from YAML (every key optional; defaults below and in the settings structs; the
// joint gains default to the robot YAML's pd_gains where noted). Unknown keys are errors that
// name the file, line and field (mato::YamlNode).
//
//   controller: centroidal_mpc          # centroidal_mpc | convex_mpc | joint_pd
//   centroidal_mpc:
//     horizon: 5                        # steps
//     time_step: 0.01                   # s per step
//     solve_period: 0.01                # s between re-solves
//     weights: {linear_momentum: [3], angular_momentum: [3], position: [3], orientation: [3],
//               joint_position: [abad, hip, knee], joint_velocity: [3], force: x,
//               joint_acceleration: x}
//     friction: 0.6
//     normal_force: [min, max]          # N
//     max_joint_acceleration: 500       # rad/s^2
//     joint_targets: plan               # plan | prediction: what the joint PD tracks
//     stance_gains: {kp: [3], kd: [3]}
//     swing_gains: {kp: [3], kd: [3]}   # default: the robot's pd_gains
//   convex_mpc:
//     horizon: 10
//     time_step: 0.026
//     solve_period: 0.026
//     mass: 9.0
//     inertia: [0.07, 0.26, 0.242]
//     weights: [12]                     # rpy, p, omega, v
//     alpha: 4.0e-5
//     friction: 0.6                     # as the full-centroidal MPC's (robots.md: 0.4)
//     max_normal_force: 150             # raised to the plan's force where larger (robots.md: 120)
//     swing: {kp: [3], kd: [3]}         # Cartesian, N/m and N s/m
//     joint_gains: {kp: [3], kd: [3]}
//   joint_pd: {gains: {kp: [3], kd: [3]}, feedforward: false}   # gains default: pd_gains
//   touchdown: {enabled, knee_velocity_jump, window, blanking, use_contact_sensing}
//   supervisor: {state_timeout, hold_time, ramp_time, settle_time, auto_start,
//                hold_after_end, damping_kd, stand_gains: {kp, kd}}  # stand: pd_gains
#include <memory>
#include <string>

#include "mato/control/controllers.hpp"
#include "mato/control/supervisor.hpp"
#include "mato/core/yaml.hpp"

namespace mato::control {

enum class ControllerKind { CentroidalMpc, ConvexMpc, JointPd };
const char* to_string(ControllerKind kind);

struct ControlConfig {
  ControllerKind kind = ControllerKind::CentroidalMpc;
  CentroidalMpcControllerSettings centroidal_mpc;
  ConvexMpcControllerSettings convex_mpc;
  JointPdSettings joint_pd;
  TouchdownSettings touchdown;
  SupervisorSettings supervisor;
};

// Defaults, with the robot's pd_gains where the comment above says so.
ControlConfig default_control_config(const model::RobotConfig& robot);
// Defaults overridden by `node` (a mapping; the keys above).
ControlConfig parse_control_config(const YamlNode& node, const model::RobotConfig& robot);
ControlConfig load_control_config(const std::string& path, const model::RobotConfig& robot);

std::unique_ptr<Controller> make_controller(const model::Robot& robot, const ControlConfig& config);

}  // namespace mato::control
