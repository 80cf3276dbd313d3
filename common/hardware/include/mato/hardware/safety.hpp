#pragma once
// The gateway's safety layer: what may reach the spine, decided from the commands offered, the
// time, and the measured state. A pure class (no I/O, no clock of its own), so every behaviour
// is tested without DDS or hardware (docs/gateway.md lists them):
//
//  * command checks on offer(): NaN / Inf anywhere, unknown flag bits, negative gains -> the
//    command is rejected (counted; the previous one stays in force and the watchdog keeps
//    running); q_des, qd_des, kp, kd, tau_ff outside the limits -> clamped (or rejected with
//    LimitPolicy::Reject), counted;
//  * watchdog: no accepted command for `command_timeout` -> damping (kp 0, kd damping_kd,
//    tau_ff 0, legs enabled) from the first cycle past the timeout until the next command;
//  * arming: the layer starts disarmed; disarmed, the legs are damped whatever is offered,
//    until arm() (an operator's explicit request). An e-stop disarms; arm() is refused while
//    the e-stop is latched;
//  * e-stop: engaged -> every leg disabled, latched until cleared by request_clear();
//  * orientation: roll or pitch beyond the limits while the legs are driven -> damping,
//    latched as a fault until request_clear() with the orientation back inside the limits;
//  * missing feedback: no valid joint reply, or (if required) no IMU -> damping;
//  * soft start: for `soft_start` seconds after a leg is enabled its torque is capped at
//    effort * t / soft_start (the command's kp, kd, tau_ff are scaled so that the spine's law,
//    evaluated at the measured state, stays under the cap).
// After a clear, the legs stay disabled until a command is offered again.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "mato/core/yaml.hpp"
#include "mato/hardware/joint_types.hpp"
#include "mato/model/robot_config.hpp"

namespace mato::hardware {

enum class LimitPolicy { Clamp, Reject };

// Per joint kind in the order abad, hip, knee.
using PerKind = std::array<double, kJointsPerLeg>;

struct SafetyConfig {
  double command_timeout = 0.020;     // s
  PerKind damping_kd{1.0, 1.0, 1.0};  // N m s/rad in damping mode (the simulator's value)
  // Operating limits; from_robot fills them from the robot YAML's joint_limits.
  PerKind q_lower{}, q_upper{}, velocity{}, effort{};
  // Chosen: 2.5 x the YAML's standing kp (80) and 4 x its kd (2).
  PerKind max_kp{200.0, 200.0, 200.0};
  PerKind max_kd{8.0, 8.0, 8.0};
  LimitPolicy limit_policy = LimitPolicy::Clamp;
  double soft_start = 1.0;  // s; 0 disables the ramp
  bool orientation_check = true;
  double max_roll = 0.5;  // rad; flips and rolls need this off or widened
  double max_pitch = 0.5;
  bool require_orientation = true;  // no IMU -> damping

  // Defaults above with the limits of `robot` (joint_limits: lower, upper, velocity, effort).
  static SafetyConfig from_robot(const model::RobotConfig& robot);
};

// Throws mato::Error naming the field if a value is out of range.
void validate(const SafetyConfig& config);
// A `safety` YAML mapping (docs/gateway.md); absent keys keep `defaults`, unknown keys are errors.
SafetyConfig parse_safety_config(const YamlNode& node, const SafetyConfig& defaults);

enum class SafetyMode { Disabled, Running, Damping, EStopped, Fault };
const char* to_string(SafetyMode mode);

// Fault bits of a cycle (SafetyOutput::faults).
namespace fault {
inline constexpr std::uint32_t kCommandTimeout = 1u << 0;
inline constexpr std::uint32_t kEStop = 1u << 1;
inline constexpr std::uint32_t kOrientation = 1u << 2;  // latched roll / pitch trip
inline constexpr std::uint32_t kNoJointState = 1u << 3;
inline constexpr std::uint32_t kNoOrientation = 1u << 4;
inline constexpr std::uint32_t kCommandRejected =
    1u << 5;  // an offer since the last cycle was rejected
inline constexpr std::uint32_t kCommandClamped = 1u << 6;  // the command in force was clamped
inline constexpr std::uint32_t kSoftStart = 1u << 7;       // a torque cap of the ramp is active
inline constexpr std::uint32_t kNotArmed = 1u << 8;        // not armed: damping
}  // namespace fault
// "command_timeout+estop" ("none" for 0).
std::string describe_faults(std::uint32_t faults);

struct SafetyCounters {
  std::uint64_t accepted = 0;  // offers accepted (clamped ones included)
  std::uint64_t rejected_nonfinite = 0;
  std::uint64_t rejected_invalid = 0;  // unknown flags, negative gains
  std::uint64_t rejected_limits = 0;   // LimitPolicy::Reject only
  std::uint64_t clamped_commands = 0;
  std::uint64_t clamped_values = 0;
  std::uint64_t timeouts = 0;  // entries into the watchdog's damping
  std::uint64_t estops = 0;    // e-stop engagements
  std::uint64_t orientation_trips = 0;
  std::uint64_t arms = 0;          // arm() granted
  std::uint64_t arm_refusals = 0;  // arm() refused (e-stop latched)
};

// The measured state at this cycle, as the gateway knows it.
struct SafetyState {
  JointVector q = JointVector::Zero();
  JointVector qd = JointVector::Zero();
  bool joints_valid = false;            // a recent good reply from both boards
  Quat orientation = Quat::Identity();  // base to world
  bool orientation_valid = false;       // a recent IMU sample
};

enum class Verdict { Accepted, Clamped, Rejected };
struct OfferResult {
  Verdict verdict = Verdict::Accepted;
  std::string reason;  // the first problem found, e.g. "kp[4] = 900 is above the limit 200"
};

struct SafetyOutput {
  JointCommand command;  // what the spine gets this cycle
  SafetyMode mode = SafetyMode::Disabled;
  std::uint32_t faults = 0;
};

class SafetyLayer {
 public:
  explicit SafetyLayer(SafetyConfig config);

  // A command received at `now` (seconds, the caller's monotonic clock).
  OfferResult offer(const JointCommand& command, double now);
  // E-stop state from all sources (engaged while any is). Engaging latches.
  void set_estop(bool engaged);
  // An explicit clear: releases a latched e-stop (if no longer engaged) and the orientation
  // fault (if the orientation is back inside the limits at the next update). Does nothing if
  // nothing is latched.
  void request_clear();
  // An operator's arm: from the next update the legs follow the commands. Refused (false, and
  // counted) while the e-stop is latched. disarm(): back to damping.
  bool arm();
  void disarm();
  bool armed() const { return armed_; }

  // The command for this cycle.
  SafetyOutput update(double now, const SafetyState& state);

  const SafetyConfig& config() const { return config_; }
  const SafetyCounters& counters() const { return counters_; }
  SafetyMode mode() const { return mode_; }
  // Seconds since the last accepted command (inf if none since start or the last clear).
  double command_age(double now) const;

 private:
  OfferResult check_and_limit(JointCommand& command);
  JointCommand damping_command(const SafetyState& state) const;
  // Scales the command of legs inside their ramp; returns true if a cap was active.
  bool apply_soft_start(JointCommand& command, double now, const SafetyState& state) const;
  bool orientation_outside(const Quat& orientation) const;

  SafetyConfig config_;
  std::optional<JointCommand> command_;  // the latest accepted (and limited) command
  double command_time_ = 0.0;
  bool command_clamped_ = false;
  bool rejected_since_update_ = false;
  bool estop_engaged_ = false;
  bool estop_latched_ = false;
  bool orientation_latched_ = false;
  bool clear_requested_ = false;
  bool timed_out_ = false;
  bool armed_ = false;
  bool held_disarmed_ = false;  // the last update damped because the layer was not armed
  SafetyMode mode_ = SafetyMode::Disabled;
  std::array<bool, kNumLegs> leg_enabled_{};  // enable bit of the last output, per leg
  std::array<double, kNumLegs> enabled_at_{};
  SafetyCounters counters_;
};

// Roll and pitch (Z-Y-X Euler angles) of a base-to-world orientation.
double roll_of(const Quat& orientation);
double pitch_of(const Quat& orientation);

}  // namespace mato::hardware
