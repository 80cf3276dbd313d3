// The safety layer, one behaviour per test, driven by a simulated 500 Hz clock (no DDS, no
// hardware, no real time). Expected values are worked out from the stated rules.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "mato/core/state_file.hpp"
#include "mato/hardware/estop_sources.hpp"
#include "mato/hardware/estop_state.hpp"
#include "mato/hardware/safety.hpp"
#include "mato/model/robot_config.hpp"

namespace mato::hardware {
namespace {

constexpr double kDt = 0.002;

SafetyConfig test_config() {
  SafetyConfig c;
  c.q_lower = {-1.4, -4.8, -0.2};
  c.q_upper = {1.4, 4.8, 2.7};
  c.velocity = {45.0, 45.0, 29.0};
  c.effort = {17.0, 17.0, 26.0};
  c.damping_kd = {0.7, 0.8, 0.9};
  return c;
}

SafetyState level_state() {
  SafetyState s;
  s.joints_valid = true;
  s.orientation_valid = true;
  return s;
}

JointCommand stand_command() {
  JointCommand c;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    c.q_des.segment<3>(3 * leg) << 0.0, -0.8, 1.6;
    c.kp.segment<3>(3 * leg).setConstant(80.0);
    c.kd.segment<3>(3 * leg).setConstant(2.0);
    c.tau_ff.segment<3>(3 * leg) << 0.5, -1.0, 2.0;
    c.flags[static_cast<std::size_t>(leg)] = kFlagEnable;
  }
  return c;
}

// The torque the spine would apply for `c` at state `s`, joint j.
double law(const JointCommand& c, const SafetyState& s, int j) {
  return c.kp[j] * (c.q_des[j] - s.q[j]) + c.kd[j] * (c.qd_des[j] - s.qd[j]) + c.tau_ff[j];
}

void expect_damping(const SafetyOutput& out, const SafetyConfig& config) {
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(out.command.kp[j], 0.0);
    EXPECT_EQ(out.command.kd[j], config.damping_kd[static_cast<std::size_t>(j % 3)]);
    EXPECT_EQ(out.command.tau_ff[j], 0.0);
    EXPECT_EQ(out.command.qd_des[j], 0.0);
  }
  for (auto f : out.command.flags) EXPECT_EQ(f, kFlagEnable);
}

void expect_disabled(const SafetyOutput& out) {
  for (auto f : out.command.flags) EXPECT_EQ(f, 0);
  EXPECT_EQ(out.command.kp, JointVector::Zero());
  EXPECT_EQ(out.command.kd, JointVector::Zero());
  EXPECT_EQ(out.command.tau_ff, JointVector::Zero());
}

// A layer an operator has armed (the layer starts disarmed: ComesUpDampingUntilArmed).
SafetyLayer armed_layer(const SafetyConfig& config) {
  SafetyLayer safety(config);
  EXPECT_TRUE(safety.arm());
  return safety;
}

TEST(Safety, LegsAreDisabledBeforeTheFirstCommand) {
  SafetyLayer safety = armed_layer(test_config());
  const SafetyOutput out = safety.update(0.0, level_state());
  EXPECT_EQ(out.mode, SafetyMode::Disabled);
  expect_disabled(out);
  EXPECT_TRUE(std::isinf(safety.command_age(0.0)));
}

// A gateway that starts (or restarts) damps, whatever commands arrive, until an explicit arm.
TEST(Safety, ComesUpDampingUntilArmed) {
  const SafetyConfig config = test_config();
  SafetyLayer safety(config);
  EXPECT_FALSE(safety.armed());
  double t = 0.0;
  SafetyOutput out;
  for (; t < 0.5; t += kDt) {
    EXPECT_EQ(safety.offer(stand_command(), t).verdict, Verdict::Accepted);
    out = safety.update(t, level_state());
    ASSERT_EQ(out.mode, SafetyMode::Damping) << "at t = " << t;
  }
  EXPECT_NE(out.faults & fault::kNotArmed, 0u);
  EXPECT_EQ(describe_faults(fault::kNotArmed), "not_armed");
  expect_damping(out, config);
  // Armed: the commands drive the legs, through a fresh soft start.
  EXPECT_TRUE(safety.arm());
  safety.offer(stand_command(), t);
  out = safety.update(t, level_state());
  EXPECT_EQ(out.mode, SafetyMode::Running);
  EXPECT_NE(out.faults & fault::kSoftStart, 0u) << "the first armed cycle ramps from zero";
  EXPECT_EQ(safety.counters().arms, 1u);
  // Disarmed: damping again.
  safety.disarm();
  safety.offer(stand_command(), t + kDt);
  EXPECT_EQ(safety.update(t + kDt, level_state()).mode, SafetyMode::Damping);
}

TEST(Safety, AnEStopDisarmsAndArmingIsRefusedWhileLatched) {
  SafetyLayer safety = armed_layer(test_config());
  double t = 0.0;
  auto cycle = [&] {
    safety.offer(stand_command(), t);
    const SafetyOutput out = safety.update(t, level_state());
    t += kDt;
    return out;
  };
  EXPECT_EQ(cycle().mode, SafetyMode::Running);
  safety.set_estop(true);
  EXPECT_EQ(cycle().mode, SafetyMode::EStopped);
  EXPECT_FALSE(safety.armed());
  EXPECT_FALSE(safety.arm()) << "arming while engaged";
  safety.set_estop(false);
  EXPECT_FALSE(safety.arm()) << "arming while latched";
  EXPECT_EQ(safety.counters().arm_refusals, 2u);
  safety.request_clear();
  SafetyOutput out = cycle();
  EXPECT_EQ(out.mode, SafetyMode::Damping) << "released, not armed: damping, not the commands";
  EXPECT_NE(out.faults & fault::kNotArmed, 0u);
  EXPECT_TRUE(safety.arm());
  EXPECT_EQ(cycle().mode, SafetyMode::Running);
}

TEST(Safety, CommandPassesUnchangedOnceSoftStartIsOver) {
  SafetyLayer safety = armed_layer(test_config());
  const JointCommand command = stand_command();
  double t = 0.0;
  SafetyOutput out;
  for (; t < 1.2; t += kDt) {
    EXPECT_EQ(safety.offer(command, t).verdict, Verdict::Accepted);
    out = safety.update(t, level_state());
  }
  EXPECT_EQ(out.mode, SafetyMode::Running);
  EXPECT_EQ(out.faults, 0u);
  EXPECT_EQ(out.command.q_des, command.q_des);
  EXPECT_EQ(out.command.kp, command.kp);
  EXPECT_EQ(out.command.kd, command.kd);
  EXPECT_EQ(out.command.tau_ff, command.tau_ff);
  EXPECT_EQ(out.command.flags, command.flags);
}

// Runs commands every cycle until `stop`, then cycles on without commands; returns the time of
// the first damping cycle.
double first_damping_after_silence(SafetyLayer& safety, double stop) {
  const JointCommand command = stand_command();
  int cycle = 0;
  for (;; ++cycle) {
    const double t = cycle * kDt;
    if (t <= stop + 1e-9) safety.offer(command, t);
    const SafetyOutput out = safety.update(t, level_state());
    if (out.mode == SafetyMode::Damping) {
      expect_damping(out, safety.config());
      EXPECT_NE(out.faults & fault::kCommandTimeout, 0u);
      return t;
    }
    EXPECT_EQ(out.mode, SafetyMode::Running) << "t = " << t;
    if (cycle > 10000) return -1.0;
  }
}

TEST(Safety, WatchdogDampsWithinOneCycleOfTheTimeout) {
  SafetyLayer safety = armed_layer(test_config());
  // Last command at 0.100 s; 20 ms later is 0.120, where the age is exactly the timeout (not
  // yet past it); the next cycle, 0.122, is the first past it.
  EXPECT_NEAR(first_damping_after_silence(safety, 0.100), 0.122, 1e-9);
  EXPECT_EQ(safety.counters().timeouts, 1u);
}

TEST(Safety, WatchdogTimeoutIsConfigurable) {
  SafetyConfig config = test_config();
  config.command_timeout = 0.05;
  SafetyLayer safety = armed_layer(config);
  EXPECT_NEAR(first_damping_after_silence(safety, 0.100), 0.152, 1e-9);
}

TEST(Safety, NextCommandEndsDampingAndEachSilenceCountsOnce) {
  SafetyLayer safety = armed_layer(test_config());
  first_damping_after_silence(safety, 0.1);
  for (int i = 0; i < 20; ++i) safety.update(0.124 + i * kDt, level_state());  // stays damped
  EXPECT_EQ(safety.counters().timeouts, 1u);
  safety.offer(stand_command(), 0.2);
  EXPECT_EQ(safety.update(0.2, level_state()).mode, SafetyMode::Running);
  EXPECT_EQ(safety.update(0.3, level_state()).mode, SafetyMode::Damping);
  EXPECT_EQ(safety.counters().timeouts, 2u);
}

TEST(Safety, OutOfLimitValuesAreClampedAndCounted) {
  SafetyLayer safety = armed_layer(test_config());
  JointCommand command = stand_command();
  command.q_des[2] = 3.0;     // knee above 2.7
  command.qd_des[0] = -50.0;  // abad below -45
  command.kp[4] = 900.0;      // above 200
  command.kd[5] = 9.0;        // above 8
  command.tau_ff[8] = -40.0;  // knee below -26
  const OfferResult result = safety.offer(command, 0.0);
  EXPECT_EQ(result.verdict, Verdict::Clamped);
  EXPECT_EQ(result.reason, "qd_des[0] = -50 is below the limit -45");  // first by joint, then field
  EXPECT_EQ(safety.counters().clamped_commands, 1u);
  EXPECT_EQ(safety.counters().clamped_values, 5u);
  SafetyOutput running;
  for (double t = 0.0; t < 1.2; t += kDt) {  // past the soft start
    safety.offer(command, t);
    running = safety.update(t, level_state());
  }
  ASSERT_EQ(running.mode, SafetyMode::Running);
  EXPECT_NE(running.faults & fault::kCommandClamped, 0u);
  EXPECT_EQ(running.command.q_des[2], 2.7);
  EXPECT_EQ(running.command.qd_des[0], -45.0);
  EXPECT_EQ(running.command.kp[4], 200.0);
  EXPECT_EQ(running.command.kd[5], 8.0);
  EXPECT_EQ(running.command.tau_ff[8], -26.0);
  EXPECT_EQ(running.command.q_des[1], -0.8);  // untouched values stay
}

TEST(Safety, RejectPolicyDropsTheWholeCommand) {
  SafetyConfig config = test_config();
  config.limit_policy = LimitPolicy::Reject;
  SafetyLayer safety = armed_layer(config);
  const JointCommand good = stand_command();
  safety.offer(good, 0.0);
  JointCommand bad = good;
  bad.tau_ff[3] = 17.5;
  const OfferResult result = safety.offer(bad, 0.002);
  EXPECT_EQ(result.verdict, Verdict::Rejected);
  EXPECT_EQ(result.reason, "tau_ff[3] = 17.5 is above the limit 17");
  EXPECT_EQ(safety.counters().rejected_limits, 1u);
  const SafetyOutput out = safety.update(0.002, level_state());
  EXPECT_NE(out.faults & fault::kCommandRejected, 0u);
  EXPECT_NEAR(safety.command_age(0.002), 0.002, 1e-12);  // the good one is still in force
}

TEST(Safety, NonFiniteCommandsAreRejectedAndDoNotFeedTheWatchdog) {
  SafetyLayer safety = armed_layer(test_config());
  safety.offer(stand_command(), 0.0);
  JointCommand nan = stand_command();
  nan.kd[7] = std::numeric_limits<double>::quiet_NaN();
  JointCommand inf = stand_command();
  inf.q_des[11] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(safety.offer(nan, 0.002).reason, "kd[7] is NaN");
  EXPECT_EQ(safety.offer(inf, 0.002).reason, "q_des[11] is Inf");
  EXPECT_EQ(safety.counters().rejected_nonfinite, 2u);
  EXPECT_EQ(safety.counters().accepted, 1u);
  // A stream of NaN commands is silence to the watchdog.
  SafetyOutput out;
  double t = 0.002;
  for (; t < 0.03; t += kDt) {
    safety.offer(nan, t);
    out = safety.update(t, level_state());
  }
  EXPECT_EQ(out.mode, SafetyMode::Damping);
  EXPECT_NE(out.faults & fault::kCommandRejected, 0u);
}

TEST(Safety, UnknownFlagsAndNegativeGainsAreRejected) {
  SafetyLayer safety = armed_layer(test_config());
  JointCommand flags = stand_command();
  flags.flags[2] = 5;
  EXPECT_EQ(safety.offer(flags, 0.0).reason,
            "flags[2] = 5 has bits other than enable (1) and wimp (2)");
  JointCommand negative = stand_command();
  negative.kp[1] = -1.0;
  EXPECT_EQ(safety.offer(negative, 0.0).reason, "kp[1] = -1 is negative");
  EXPECT_EQ(safety.counters().rejected_invalid, 2u);
  EXPECT_EQ(safety.update(0.0, level_state()).mode, SafetyMode::Disabled);
}

TEST(Safety, EStopDisablesEveryLegUntilExplicitlyCleared) {
  SafetyLayer safety = armed_layer(test_config());
  double t = 0.0;
  auto cycle = [&] {
    safety.offer(stand_command(), t);
    const SafetyOutput out = safety.update(t, level_state());
    t += kDt;
    return out;
  };
  EXPECT_EQ(cycle().mode, SafetyMode::Running);
  safety.set_estop(true);
  SafetyOutput out = cycle();
  EXPECT_EQ(out.mode, SafetyMode::EStopped);
  EXPECT_NE(out.faults & fault::kEStop, 0u);
  expect_disabled(out);
  // The source releases: still latched.
  safety.set_estop(false);
  EXPECT_EQ(cycle().mode, SafetyMode::EStopped);
  // A clear while a source is engaged does nothing.
  safety.set_estop(true);
  safety.request_clear();
  EXPECT_EQ(cycle().mode, SafetyMode::EStopped);
  EXPECT_EQ(safety.counters().estops, 2u);
  // Released and cleared: the e-stop disarmed the layer, so damping until an arm, then
  // disabled until the controller commands again.
  safety.set_estop(false);
  safety.request_clear();
  out = safety.update(t, level_state());
  EXPECT_EQ(out.mode, SafetyMode::Damping);
  EXPECT_TRUE(safety.arm());
  out = safety.update(t, level_state());
  EXPECT_EQ(out.mode, SafetyMode::Disabled);
  expect_disabled(out);
  EXPECT_EQ(cycle().mode, SafetyMode::Running);
}

TEST(Safety, SoftStartCapsTheTorqueLinearlyOverTheRamp) {
  SafetyLayer safety = armed_layer(test_config());
  SafetyState state = level_state();
  state.q.setConstant(0.3);  // far from the stand pose: the knee law asks 80 * 1.3 + 2 = 106 N m
  state.qd.setConstant(-0.5);
  const JointCommand command = stand_command();
  const double enable = 0.5;
  safety.offer(command, enable);
  SafetyOutput first = safety.update(enable, state);
  EXPECT_EQ(first.mode, SafetyMode::Running);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(law(first.command, state, j), 0.0);  // ramp at 0
  for (double fraction : {0.1, 0.25, 0.5, 0.9}) {
    const double t = enable + fraction * 1.0;
    safety.offer(command, t);
    const SafetyOutput out = safety.update(t, state);
    EXPECT_NE(out.faults & fault::kSoftStart, 0u);
    for (int j = 0; j < kNumJoints; ++j) {
      const double cap = fraction * test_config().effort[static_cast<std::size_t>(j % 3)];
      const double asked = law(command, state, j);
      const double got = law(out.command, state, j);
      if (std::abs(asked) > cap) {
        EXPECT_NEAR(std::abs(got), cap, 1e-9) << "joint " << j << " at " << fraction;
        EXPECT_GT(got * asked, 0.0);  // same direction
      } else {
        EXPECT_NEAR(got, asked, 1e-12);
      }
    }
  }
  safety.offer(command, enable + 1.0);
  const SafetyOutput done = safety.update(enable + 1.0, state);
  EXPECT_EQ(done.faults & fault::kSoftStart, 0u);
  EXPECT_EQ(done.command.kp, command.kp);
}

TEST(Safety, SoftStartRestartsWhenALegIsEnabledAgain) {
  SafetyLayer safety = armed_layer(test_config());
  SafetyState state = level_state();
  state.q.setConstant(0.3);
  JointCommand command = stand_command();
  for (double t = 0.0; t < 1.5; t += kDt) {
    safety.offer(command, t);
    safety.update(t, state);
  }
  command.flags[1] = 0;  // FL off
  safety.offer(command, 1.5);
  safety.update(1.5, state);
  command.flags[1] = kFlagEnable;  // and on again
  safety.offer(command, 1.502);
  const SafetyOutput out = safety.update(1.502, state);
  for (int j = 3; j < 6; ++j) EXPECT_EQ(law(out.command, state, j), 0.0);  // FL ramp restarts at 0
  for (int j = 0; j < 3; ++j)
    EXPECT_EQ(law(out.command, state, j), law(command, state, j));  // FR unaffected
}

TEST(Safety, RollOrPitchBeyondTheLimitDampsAndLatches) {
  SafetyLayer safety = armed_layer(test_config());
  SafetyState tilted = level_state();
  tilted.orientation = Quat(Eigen::AngleAxisd(0.6, Vec3::UnitX()));  // roll 0.6 > 0.5
  safety.offer(stand_command(), 0.0);
  EXPECT_EQ(safety.update(0.0, level_state()).mode, SafetyMode::Running);
  safety.offer(stand_command(), 0.002);
  SafetyOutput out = safety.update(0.002, tilted);
  EXPECT_EQ(out.mode, SafetyMode::Fault);
  EXPECT_NE(out.faults & fault::kOrientation, 0u);
  expect_damping(out, safety.config());
  // Back to level: still latched; a clear while tilted does nothing.
  safety.offer(stand_command(), 0.004);
  EXPECT_EQ(safety.update(0.004, level_state()).mode, SafetyMode::Fault);
  safety.request_clear();
  EXPECT_EQ(safety.update(0.006, tilted).mode, SafetyMode::Fault);
  safety.request_clear();
  EXPECT_EQ(safety.update(0.008, level_state()).mode, SafetyMode::Disabled);
  safety.offer(stand_command(), 0.010);
  EXPECT_EQ(safety.update(0.010, level_state()).mode, SafetyMode::Running);
  EXPECT_EQ(safety.counters().orientation_trips, 1u);
}

TEST(Safety, PitchTripsToo) {
  SafetyLayer safety = armed_layer(test_config());
  SafetyState pitched = level_state();
  pitched.orientation = Quat(Eigen::AngleAxisd(-0.55, Vec3::UnitY()));
  safety.offer(stand_command(), 0.0);
  EXPECT_EQ(safety.update(0.0, pitched).mode, SafetyMode::Fault);
  // Yaw alone never trips.
  SafetyLayer other = armed_layer(test_config());
  SafetyState yawed = level_state();
  yawed.orientation = Quat(Eigen::AngleAxisd(3.0, Vec3::UnitZ()));
  other.offer(stand_command(), 0.0);
  EXPECT_EQ(other.update(0.0, yawed).mode, SafetyMode::Running);
}

TEST(Safety, OrientationCheckCanBeSwitchedOff) {
  SafetyConfig config = test_config();
  config.orientation_check = false;
  SafetyLayer safety = armed_layer(config);
  SafetyState upside_down = level_state();
  upside_down.orientation = Quat(Eigen::AngleAxisd(3.0, Vec3::UnitX()));
  safety.offer(stand_command(), 0.0);
  EXPECT_EQ(safety.update(0.0, upside_down).mode, SafetyMode::Running);
}

TEST(Safety, MissingFeedbackDamps) {
  SafetyLayer safety = armed_layer(test_config());
  safety.offer(stand_command(), 0.0);
  SafetyState no_joints = level_state();
  no_joints.joints_valid = false;
  SafetyOutput out = safety.update(0.0, no_joints);
  EXPECT_EQ(out.mode, SafetyMode::Damping);
  EXPECT_EQ(out.faults & fault::kNoJointState, fault::kNoJointState);
  SafetyState no_imu = level_state();
  no_imu.orientation_valid = false;
  out = safety.update(0.0, no_imu);
  EXPECT_EQ(out.mode, SafetyMode::Damping);
  EXPECT_NE(out.faults & fault::kNoOrientation, 0u);

  SafetyConfig bench = test_config();
  bench.require_orientation = false;
  SafetyLayer on_stand = armed_layer(bench);
  on_stand.offer(stand_command(), 0.0);
  EXPECT_EQ(on_stand.update(0.0, no_imu).mode, SafetyMode::Running);
}

TEST(Safety, ConfigFromTheRobotYamlAndFromYaml) {
  const model::RobotConfig robot =
      model::load_robot_config(MATO_DEPLOY_DIR "/robots/mini_cheetah.yaml");
  const SafetyConfig from_robot = SafetyConfig::from_robot(robot);
  EXPECT_EQ(from_robot.q_upper[2], 2.7);
  EXPECT_EQ(from_robot.q_lower[1], -4.8);
  EXPECT_EQ(from_robot.effort[2], 26.0);
  EXPECT_EQ(from_robot.velocity[2], 29.0);

  const YamlNode node = YamlNode::load_string(
      "command_timeout: 0.05\nmax_kp: [100, 100, 120]\nlimit_policy: reject\n"
      "orientation: {enabled: false, max_roll: 1.0}\n",
      "safety.yaml");
  const SafetyConfig parsed = parse_safety_config(node, from_robot);
  EXPECT_EQ(parsed.command_timeout, 0.05);
  EXPECT_EQ(parsed.max_kp[2], 120.0);
  EXPECT_EQ(parsed.limit_policy, LimitPolicy::Reject);
  EXPECT_FALSE(parsed.orientation_check);
  EXPECT_EQ(parsed.max_roll, 1.0);
  EXPECT_EQ(parsed.effort[2], 26.0);  // kept from the defaults

  auto error_of = [&](const std::string& text) {
    try {
      parse_safety_config(YamlNode::load_string(text, "safety.yaml"), from_robot);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("max_kd: [1, -2, 3]\n").find("max_kd[1]"), std::string::npos)
      << error_of("max_kd: [1, -2, 3]\n");
  EXPECT_NE(error_of("limit_policy: ignore\n").find("limit_policy"), std::string::npos);
  EXPECT_NE(error_of("comand_timeout: 1\n").find("comand_timeout"), std::string::npos);
  EXPECT_NE(error_of("command_timeout: 0\n").find("command_timeout"), std::string::npos);
}

TEST(EStopSources, EngagedWhileAnySourceIs) {
  EStopSources sources;
  EXPECT_FALSE(sources.engaged());
  sources.apply("cli", 1, true);
  sources.apply("gamepad", 2, true);
  sources.apply("cli", 1, false);
  EXPECT_TRUE(sources.engaged());
  EXPECT_EQ(sources.engaged_sources(), std::vector<std::string>{"gamepad"});
  sources.apply("gamepad", 2, true);  // repeated samples do not count twice
  sources.apply("gamepad", 2, false);
  EXPECT_FALSE(sources.engaged());
  sources.apply("other", 3, false);
  EXPECT_FALSE(sources.engaged());
}

// The name is not the identity: another writer saying "operator, released" does not release
// what the operator's writer engaged while that writer still says engaged.
TEST(EStopSources, ASecondWriterWithTheSameNameCannotRelease) {
  EStopSources sources;
  sources.apply("operator", 11, true);
  sources.apply("operator", 22, false);
  EXPECT_TRUE(sources.engaged());
  EXPECT_EQ(sources.engaged_sources(), std::vector<std::string>{"operator"});
  sources.apply("operator", 22, true);  // both engaged: both must release
  sources.apply("operator", 11, false);
  EXPECT_TRUE(sources.engaged());
  sources.apply("operator", 22, false);
  EXPECT_FALSE(sources.engaged());
}

// `mato estop engage` writes and exits: its latch outlives the writer, and a later
// `mato estop release` (another writer) releases it by name.
TEST(EStopSources, AGoneWritersLatchIsReleasedByItsName) {
  EStopSources sources;
  sources.apply("operator", 11, true);
  sources.apply("gamepad", 12, true);
  EXPECT_FALSE(sources.writers_alive({11, 12}));
  sources.apply("operator", 13, false);
  EXPECT_TRUE(sources.engaged()) << "writer 11 is alive and still says engaged";
  EXPECT_TRUE(sources.writers_alive({12, 13}));  // 11 went away: still engaged
  EXPECT_EQ(sources.engaged_sources(), (std::vector<std::string>{"gamepad", "operator"}));
  sources.apply("operator", 13, false);
  EXPECT_EQ(sources.engaged_sources(), std::vector<std::string>{"gamepad"});
  EXPECT_TRUE(sources.has_writer_latches());
}

TEST(EStopSources, RestoredSourcesAreReleasedByTheirName) {
  EStopSources sources;
  sources.restore({"operator", "gamepad"});
  EXPECT_TRUE(sources.engaged());
  sources.apply("operator", 5, false);
  EXPECT_EQ(sources.engaged_sources(), std::vector<std::string>{"gamepad"});
  sources.apply("gamepad", 6, true);   // the gamepad's writer is alive and re-sends: its own latch
  sources.apply("gamepad", 7, false);  // the restored entry goes, the live writer's stays
  EXPECT_TRUE(sources.engaged());
  sources.apply("gamepad", 6, false);
  EXPECT_FALSE(sources.engaged());
  sources.restore_unknown();  // an unreadable state file: any release clears it
  EXPECT_EQ(sources.engaged_sources(), std::vector<std::string>{EStopSources::kUnknownSource});
  sources.apply("anyone", 8, false);
  EXPECT_FALSE(sources.engaged());
}

std::filesystem::path fresh_dir(const char* name) {
  const auto dir =
      std::filesystem::temp_directory_path() / fmt::format("mato_estop_{}_{}", name, ::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The latch survives a restart: a second EStopState on the same file restores the sources.
TEST(EStopState, TheLatchSurvivesARestart) {
  const auto file = fresh_dir("restart") / "estop";
  {
    EStopSources sources;
    EStopState state(file, sources);
    EXPECT_FALSE(sources.engaged());
    EXPECT_EQ(state.restore_problem(), "");
    sources.apply("operator", 3, true);
    EXPECT_TRUE(state.save(sources));
  }
  EStopSources after;
  EStopState state(file, after);
  EXPECT_TRUE(after.engaged()) << "a restart forgot the latch";
  EXPECT_EQ(after.engaged_sources(), std::vector<std::string>{"operator"});
  after.apply("operator", 9, false);
  EXPECT_TRUE(state.save(after));
  EStopSources released;
  EStopState third(file, released);
  EXPECT_FALSE(released.engaged());
}

TEST(EStopState, AnUnreadableFileLatchesAndAnUnwritableOneIsAnError) {
  const auto dir = fresh_dir("bad");
  const auto file = dir / "estop";
  std::ofstream(file) << "something else\noperator\n";
  EStopSources sources;
  EStopState state(file, sources);
  EXPECT_TRUE(sources.engaged()) << "fail safe: an unreadable latch is engaged";
  EXPECT_NE(state.restore_problem().find("not a"), std::string::npos) << state.restore_problem();
  EStopSources again;  // written back as a readable latch, still engaged
  EStopState reread(file, again);
  EXPECT_TRUE(again.engaged());
  EXPECT_EQ(reread.restore_problem(), "");
  EStopSources none;
  try {
    EStopState unwritable(dir / "missing" / "estop", none);
    ADD_FAILURE() << "a latch that cannot be persisted was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/estop"), std::string::npos) << e.what();
  }
}

TEST(Safety, FaultNames) {
  EXPECT_EQ(describe_faults(0), "none");
  EXPECT_EQ(describe_faults(fault::kCommandTimeout | fault::kEStop), "command_timeout+estop");
  EXPECT_NEAR(roll_of(Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX()))), 0.3, 1e-12);
  EXPECT_NEAR(pitch_of(Quat(Eigen::AngleAxisd(-0.2, Vec3::UnitY()))), -0.2, 1e-12);
}

}  // namespace
}  // namespace mato::hardware
