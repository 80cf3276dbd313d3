#pragma once
// Everything about the simulated world that the robot files and the motion do not say:
// integration step, gravity, contact and joint-stop softness, motor limits. Physical units
// throughout; ODE's erp/cfm are derived from them (soft_constraint.hpp), never configured.
#include <array>
#include <optional>

#include "mato/core/types.hpp"
#include "mato/core/yaml.hpp"

namespace mato::sim {

// Per joint kind, in the order abad, hip, knee.
using PerJointKind = std::array<double, kJointsPerLeg>;

struct ContactConfig {
  double friction = 0.8;     // Coulomb coefficient (ODE friction pyramid, dContactApprox1)
  double stiffness = 5.0e4;  // N/m per contact point: a 9 kg robot on 4 feet sinks 0.44 mm
  double damping = 300.0;    // N s/m per contact point: damping ratio about 0.45 per foot
  int max_points = 4;        // contact points per pair of touching geometries
};

// Hard joint stops at the URDF's limits (the YAML's operating limits are the planner's).
// Defaults: the Mini Cheetah simulator's soft stops (robots.md: kp 100, kd 0.4).
struct JointStopConfig {
  double stiffness = 100.0;  // N m/rad
  double damping = 0.4;      // N m s/rad
};

// Optional DC-motor torque-speed line at the joint: while the torque drives the joint in the
// direction it already turns, |tau| <= stall_torque (1 - |qd| / no_load_velocity) (and never
// above the effort limit). Braking torque is limited by the effort limit only.
struct TorqueSpeedConfig {
  PerJointKind stall_torque{};      // N m at the joint
  PerJointKind no_load_velocity{};  // rad/s at the joint
};

struct MotorConfig {
  double low_torque_limit = 6.0;           // N m, legs in LEG_LOW_TORQUE (robots.md "wimp" mode)
  PerJointKind damping_kd{1.0, 1.0, 1.0};  // N m s/rad, damping mode (e-stop, command timeout)
  // Commands with a gain outside [0, max] are rejected (command_check.hpp).
  PerJointKind max_kp{500.0, 500.0, 500.0};  // N m/rad
  PerJointKind max_kd{10.0, 10.0, 10.0};     // N m s/rad: kd h / I stays < 2 for every link
  std::optional<TorqueSpeedConfig> torque_speed;
};

struct TerrainBuildConfig {
  double depth = 1.0;     // m, how far terrain solids extend below their surface
  double extent = 1.0e3;  // m, half-size of the ground when it must be built from boxes (gaps)
};

struct SimConfig {
  double time_step = 1.0e-3;             // s, one dWorldStep
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  // m/s^2; zero is fine
  bool fixed_base = false;               // weld the base to the world (tests, hanging robot)
  bool joint_friction = true;            // URDF <dynamics damping friction> of every joint
  bool armature = true;                  // the YAML's reflected rotor inertia (see docs/sim.md)
  // ODE's constraint force mixing on the rigid joint rows (hinges, welds, friction): a numerical
  // regularisation, (m/s)/N; the rows give by cfm * force. ODE's double-precision default.
  double joint_cfm = 1.0e-10;
  ContactConfig contact;
  JointStopConfig joint_stops;
  MotorConfig motors;
  TerrainBuildConfig terrain;
};

// Throws mato::Error naming the field if a value is out of range.
void validate(const SimConfig& config);

// Reads a `sim` YAML mapping (schema in docs/sim.md; unknown keys are errors). Entries absent
// from the file keep their value in `defaults`.
SimConfig parse_sim_config(const YamlNode& node, const SimConfig& defaults = {});

}  // namespace mato::sim
