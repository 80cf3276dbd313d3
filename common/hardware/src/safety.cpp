#include "mato/hardware/safety.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mato/core/error.hpp"

namespace mato::hardware {
namespace {

constexpr std::array<const char*, 3> kKinds = {"abad", "hip", "knee"};
constexpr std::int32_t kKnownFlags = kFlagEnable | kFlagWimp;

double kind_value(const PerKind& values, int joint) {
  return values[static_cast<std::size_t>(joint % kJointsPerLeg)];
}

// First non-finite entry of a command, as "q_des[3] is NaN".
std::optional<std::string> first_nonfinite(const JointCommand& c) {
  const std::array<std::pair<const char*, const JointVector*>, 5> fields = {
      {{"q_des", &c.q_des},
       {"qd_des", &c.qd_des},
       {"kp", &c.kp},
       {"kd", &c.kd},
       {"tau_ff", &c.tau_ff}}};
  for (const auto& [name, values] : fields)
    for (int j = 0; j < kNumJoints; ++j)
      if (!std::isfinite((*values)[j]))
        return fmt::format("{}[{}] is {}", name, j, std::isnan((*values)[j]) ? "NaN" : "Inf");
  return std::nullopt;
}

PerKind parse_per_kind(const YamlNode& node, bool positive) {
  const std::vector<double> values = node.as_doubles(kJointsPerLeg);
  PerKind out{};
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (positive ? !(values[k] > 0.0) : !(values[k] >= 0.0))
      node.at(k).fail_here("{} must be {}, got {}", kKinds[k], positive ? "positive" : ">= 0",
                           values[k]);
    out[k] = values[k];
  }
  return out;
}

}  // namespace

SafetyConfig SafetyConfig::from_robot(const model::RobotConfig& robot) {
  SafetyConfig config;
  for (std::size_t k = 0; k < kJointsPerLeg; ++k) {
    const model::JointLimitConfig& limit = robot.joint_limits[k];
    config.q_lower[k] = limit.lower;
    config.q_upper[k] = limit.upper;
    config.velocity[k] = limit.velocity;
    config.effort[k] = limit.effort;
  }
  validate(config);
  return config;
}

void validate(const SafetyConfig& c) {
  ensure(c.command_timeout > 0.0, "safety.command_timeout must be positive, got {}",
         c.command_timeout);
  ensure(c.soft_start >= 0.0, "safety.soft_start must be >= 0, got {}", c.soft_start);
  ensure(c.max_roll > 0.0 && c.max_pitch > 0.0, "safety.orientation limits must be positive");
  for (std::size_t k = 0; k < kJointsPerLeg; ++k) {
    ensure(c.q_lower[k] < c.q_upper[k], "safety: {} position limits [{}, {}] are empty", kKinds[k],
           c.q_lower[k], c.q_upper[k]);
    ensure(c.velocity[k] > 0.0 && c.effort[k] > 0.0,
           "safety: {} velocity and effort limits must be positive", kKinds[k]);
    ensure(c.max_kp[k] >= 0.0 && c.max_kd[k] >= 0.0 && c.damping_kd[k] >= 0.0,
           "safety: {} gain limits and damping must be >= 0", kKinds[k]);
  }
}

SafetyConfig parse_safety_config(const YamlNode& node, const SafetyConfig& defaults) {
  node.expect_only_keys({"command_timeout", "damping_kd", "max_kp", "max_kd", "limit_policy",
                         "soft_start", "orientation", "require_orientation"});
  SafetyConfig c = defaults;
  c.command_timeout = node.get_or("command_timeout", c.command_timeout);
  if (auto n = node.find("damping_kd")) c.damping_kd = parse_per_kind(*n, false);
  if (auto n = node.find("max_kp")) c.max_kp = parse_per_kind(*n, false);
  if (auto n = node.find("max_kd")) c.max_kd = parse_per_kind(*n, false);
  if (auto n = node.find("limit_policy")) {
    const auto policy = n->as<std::string>();
    if (policy == "clamp") {
      c.limit_policy = LimitPolicy::Clamp;
    } else if (policy == "reject") {
      c.limit_policy = LimitPolicy::Reject;
    } else {
      n->fail_here("expected clamp or reject, got '{}'", policy);
    }
  }
  c.soft_start = node.get_or("soft_start", c.soft_start);
  if (auto n = node.find("orientation")) {
    n->expect_only_keys({"enabled", "max_roll", "max_pitch"});
    c.orientation_check = n->get_or("enabled", c.orientation_check);
    c.max_roll = n->get_or("max_roll", c.max_roll);
    c.max_pitch = n->get_or("max_pitch", c.max_pitch);
  }
  c.require_orientation = node.get_or("require_orientation", c.require_orientation);
  try {
    validate(c);
  } catch (const Error& e) {
    node.fail_here("{}", e.what());
  }
  return c;
}

const char* to_string(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::Disabled: return "disabled";
    case SafetyMode::Running: return "running";
    case SafetyMode::Damping: return "damping";
    case SafetyMode::EStopped: return "estopped";
    case SafetyMode::Fault: return "fault";
  }
  return "?";
}

std::string describe_faults(std::uint32_t faults) {
  static constexpr std::array<std::pair<std::uint32_t, const char*>, 9> kNames = {{
      {fault::kCommandTimeout, "command_timeout"},
      {fault::kEStop, "estop"},
      {fault::kOrientation, "orientation"},
      {fault::kNoJointState, "no_joint_state"},
      {fault::kNoOrientation, "no_orientation"},
      {fault::kCommandRejected, "command_rejected"},
      {fault::kCommandClamped, "command_clamped"},
      {fault::kSoftStart, "soft_start"},
      {fault::kNotArmed, "not_armed"},
  }};
  std::string text;
  for (const auto& [bit, name] : kNames)
    if ((faults & bit) != 0) text.append(text.empty() ? "" : "+").append(name);
  return text.empty() ? "none" : text;
}

double roll_of(const Quat& orientation) {
  const Mat3 r = orientation.toRotationMatrix();
  return std::atan2(r(2, 1), r(2, 2));
}

double pitch_of(const Quat& orientation) {
  const Mat3 r = orientation.toRotationMatrix();
  return -std::asin(std::clamp(r(2, 0), -1.0, 1.0));
}

SafetyLayer::SafetyLayer(SafetyConfig config) : config_(std::move(config)) { validate(config_); }

double SafetyLayer::command_age(double now) const {
  return command_ ? now - command_time_ : std::numeric_limits<double>::infinity();
}

OfferResult SafetyLayer::offer(const JointCommand& command, double now) {
  JointCommand limited = command;
  OfferResult result = check_and_limit(limited);
  if (result.verdict == Verdict::Rejected) {
    rejected_since_update_ = true;
    return result;
  }
  ++counters_.accepted;
  command_ = limited;
  command_time_ = now;
  command_clamped_ = result.verdict == Verdict::Clamped;
  return result;
}

OfferResult SafetyLayer::check_and_limit(JointCommand& c) {
  if (auto problem = first_nonfinite(c)) {
    ++counters_.rejected_nonfinite;
    return {Verdict::Rejected, *problem};
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::int32_t flags = c.flags[static_cast<std::size_t>(leg)];
    if ((flags & ~kKnownFlags) != 0) {
      ++counters_.rejected_invalid;
      return {
          Verdict::Rejected,
          fmt::format("flags[{}] = {} has bits other than enable (1) and wimp (2)", leg, flags)};
    }
  }
  for (int j = 0; j < kNumJoints; ++j) {
    if (c.kp[j] < 0.0 || c.kd[j] < 0.0) {
      ++counters_.rejected_invalid;
      return {Verdict::Rejected, fmt::format("{}[{}] = {} is negative", c.kp[j] < 0.0 ? "kp" : "kd",
                                             j, c.kp[j] < 0.0 ? c.kp[j] : c.kd[j])};
    }
  }
  // Limits: each value into [low, high]; the first violation names the command's verdict.
  std::string first;
  std::uint64_t clamped = 0;
  auto limit = [&](const char* name, JointVector& values, int j, double low, double high) {
    const double v = values[j];
    if (v >= low && v <= high) return;
    if (first.empty())
      first = fmt::format("{}[{}] = {} is {} the limit {}", name, j, v, v < low ? "below" : "above",
                          v < low ? low : high);
    values[j] = std::clamp(v, low, high);
    ++clamped;
  };
  JointCommand limited = c;
  for (int j = 0; j < kNumJoints; ++j) {
    limit("q_des", limited.q_des, j, kind_value(config_.q_lower, j),
          kind_value(config_.q_upper, j));
    limit("qd_des", limited.qd_des, j, -kind_value(config_.velocity, j),
          kind_value(config_.velocity, j));
    limit("kp", limited.kp, j, 0.0, kind_value(config_.max_kp, j));
    limit("kd", limited.kd, j, 0.0, kind_value(config_.max_kd, j));
    limit("tau_ff", limited.tau_ff, j, -kind_value(config_.effort, j),
          kind_value(config_.effort, j));
  }
  if (clamped == 0) return {Verdict::Accepted, ""};
  if (config_.limit_policy == LimitPolicy::Reject) {
    ++counters_.rejected_limits;
    return {Verdict::Rejected, first};
  }
  ++counters_.clamped_commands;
  counters_.clamped_values += clamped;
  c = limited;
  return {Verdict::Clamped, first};
}

void SafetyLayer::set_estop(bool engaged) {
  if (engaged && !estop_engaged_) ++counters_.estops;
  estop_engaged_ = engaged;
  if (engaged) {
    estop_latched_ = true;
    armed_ = false;
  }
}

void SafetyLayer::request_clear() { clear_requested_ = true; }

bool SafetyLayer::arm() {
  if (estop_latched_ || estop_engaged_) {
    ++counters_.arm_refusals;
    return false;
  }
  if (!armed_) ++counters_.arms;
  armed_ = true;
  return true;
}

void SafetyLayer::disarm() { armed_ = false; }

bool SafetyLayer::orientation_outside(const Quat& orientation) const {
  return std::abs(roll_of(orientation)) > config_.max_roll ||
         std::abs(pitch_of(orientation)) > config_.max_pitch;
}

JointCommand SafetyLayer::damping_command(const SafetyState& state) const {
  JointCommand c;
  if (state.joints_valid) c.q_des = state.q;  // irrelevant with kp 0, but a sane value to send
  for (int j = 0; j < kNumJoints; ++j) c.kd[j] = kind_value(config_.damping_kd, j);
  c.flags.fill(kFlagEnable);
  return c;
}

bool SafetyLayer::apply_soft_start(JointCommand& c, double now, const SafetyState& state) const {
  if (config_.soft_start <= 0.0) return false;
  bool capped = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double ramp = (now - enabled_at_[static_cast<std::size_t>(leg)]) / config_.soft_start;
    if (ramp >= 1.0 || (c.flags[static_cast<std::size_t>(leg)] & kFlagEnable) == 0) continue;
    const double fraction = std::max(ramp, 0.0);
    for (int kind = 0; kind < kJointsPerLeg; ++kind) {
      const int j = joint_index(leg, kind);
      const double cap = fraction * kind_value(config_.effort, j);
      double scale = fraction;  // without feedback: scale the whole law
      if (state.joints_valid) {
        const double tau = c.kp[j] * (c.q_des[j] - state.q[j]) +
                           c.kd[j] * (c.qd_des[j] - state.qd[j]) + c.tau_ff[j];
        scale = std::abs(tau) > cap ? cap / std::abs(tau) : 1.0;
      }
      if (scale < 1.0) {
        c.kp[j] *= scale;
        c.kd[j] *= scale;
        c.tau_ff[j] *= scale;
        capped = true;
      }
    }
  }
  return capped;
}

SafetyOutput SafetyLayer::update(double now, const SafetyState& state) {
  SafetyOutput out;
  if (rejected_since_update_) out.faults |= fault::kCommandRejected;
  rejected_since_update_ = false;

  if (clear_requested_) {
    clear_requested_ = false;
    bool released = false;
    if (estop_latched_ && !estop_engaged_) {
      estop_latched_ = false;
      released = true;
    }
    if (orientation_latched_ && !estop_latched_ && state.orientation_valid &&
        !orientation_outside(state.orientation)) {
      orientation_latched_ = false;
      released = true;
    }
    if (released) {
      command_.reset();  // legs stay off until the controller commands again
      timed_out_ = false;
    }
  }

  const bool have_command = command_.has_value();
  const bool timed_out = have_command && now - command_time_ > config_.command_timeout;
  if (timed_out && !timed_out_) ++counters_.timeouts;
  timed_out_ = timed_out;

  // Would the legs be driven this cycle? Then the orientation may trip.
  if (config_.orientation_check && state.orientation_valid && !estop_latched_ &&
      !orientation_latched_ && have_command && orientation_outside(state.orientation)) {
    orientation_latched_ = true;
    ++counters_.orientation_trips;
  }

  if (estop_latched_) {
    out.mode = SafetyMode::EStopped;
    out.faults |= fault::kEStop;
    out.command = JointCommand::disabled();
  } else if (orientation_latched_) {
    out.mode = SafetyMode::Fault;
    out.faults |= fault::kOrientation;
    out.command = damping_command(state);
  } else if (!armed_) {
    out.mode = SafetyMode::Damping;
    out.faults |= fault::kNotArmed;
    out.command = damping_command(state);
  } else if (!have_command) {
    out.mode = SafetyMode::Disabled;
    out.command = JointCommand::disabled();
  } else if (timed_out || !state.joints_valid ||
             (config_.require_orientation && !state.orientation_valid)) {
    out.mode = SafetyMode::Damping;
    if (timed_out) out.faults |= fault::kCommandTimeout;
    if (!state.joints_valid) out.faults |= fault::kNoJointState;
    if (config_.require_orientation && !state.orientation_valid)
      out.faults |= fault::kNoOrientation;
    out.command = damping_command(state);
  } else {
    out.mode = SafetyMode::Running;
    out.command = *command_;
    if (command_clamped_) out.faults |= fault::kCommandClamped;
  }

  // A leg whose enable bit rises starts its soft start now; so do all legs on the first
  // cycle they are driven after being held damped while disarmed.
  const bool first_armed_cycle = held_disarmed_ && out.mode == SafetyMode::Running;
  if ((out.faults & fault::kNotArmed) != 0) held_disarmed_ = true;
  if (out.mode == SafetyMode::Running) held_disarmed_ = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    const bool enabled = (out.command.flags[l] & kFlagEnable) != 0;
    if (enabled && (!leg_enabled_[l] || first_armed_cycle)) enabled_at_[l] = now;
    leg_enabled_[l] = enabled;
  }
  if (out.mode == SafetyMode::Running && apply_soft_start(out.command, now, state))
    out.faults |= fault::kSoftStart;
  mode_ = out.mode;
  return out;
}

}  // namespace mato::hardware
