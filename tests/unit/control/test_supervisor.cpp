// The supervisor's modes and its answers to bad input: a state with NaN, a stale state stream,
// a plan for another robot or other joints, a QP that fails. The command is always finite,
// the status says why, and control recovers when good input returns.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mato/control/config.hpp"
#include "mato/control/executed_plans.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

using ::testing::HasSubstr;

constexpr double kDt = 0.002;

struct Fixture {
  const model::Robot& robot = testing::mini_cheetah();
  ControlConfig config = default_control_config(robot.config);
  std::unique_ptr<Supervisor> supervisor;
  RobotState state;
  double now = 10.0;

  explicit Fixture(ControlConfig c = default_control_config(testing::mini_cheetah().config))
      : config(std::move(c)) {
    config.supervisor.ramp_time = 0.2;
    config.supervisor.settle_time = 0.1;
    config.supervisor.hold_after_end = 0.1;
    supervisor =
        std::make_unique<Supervisor>(robot, make_controller(robot, config), config.supervisor);
    state.q = testing::standing_configuration(robot);
  }
  const JointCommand& tick(double age = 0.0, const RobotState* s = nullptr) {
    now += kDt;
    const JointCommand& c = supervisor->update(now, s ? s : &state, age);
    EXPECT_TRUE(c.all_finite());
    return c;
  }
  void run(double seconds) {
    for (double t = 0; t < seconds; t += kDt) tick();
  }
  Mode mode() const { return supervisor->status().mode; }
  std::string message() const { return std::string(supervisor->status().message()); }
};

TEST(Supervisor, IdleUntilAStateThenStandsUpAlongARamp) {
  Fixture f;
  const JointCommand& idle = f.supervisor->update(f.now, nullptr, 0.0);
  EXPECT_EQ(f.mode(), Mode::Idle);
  EXPECT_TRUE(idle.all_finite());
  EXPECT_EQ(idle.kp.maxCoeff(), 0.0);
  // The robot lies with its legs folded: the stand starts there, not with a jump.
  f.state.q.tail<kNumJoints>().setConstant(0.5);
  const JointCommand first = f.tick();
  EXPECT_EQ(f.mode(), Mode::Standing);
  EXPECT_LT((first.q_des - f.state.q.tail<kNumJoints>()).cwiseAbs().maxCoeff(), 1e-3);
  f.run(0.3);
  const JointVector stand = Eigen::Map<const JointVector>(f.robot.config.standing_joints.data());
  EXPECT_LT((f.supervisor->command().q_des - stand).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(f.supervisor->command().kp[0], f.robot.config.kp[0]);
}

TEST(Supervisor, TracksAPlanAfterSettlingThenStandsAgain) {
  Fixture f;
  f.run(0.3);
  ConfigVector q = testing::standing_configuration(f.robot, Vec3::Zero(), 0.27);
  q[7 + 1] += 0.1;  // the plan starts at another pose
  const Plan plan(testing::standing_trajectory(f.robot, q, 0.3, 0.01), f.robot.config, {}, 42);
  f.supervisor->set_plan(&plan);
  f.tick();
  EXPECT_EQ(f.mode(), Mode::Standing);
  EXPECT_EQ(f.supervisor->status().plan_id, 42u);
  EXPECT_THAT(f.message(), HasSubstr("plan 42 waiting"));
  f.run(0.35);  // ramp 0.2 + settle 0.1
  EXPECT_EQ(f.mode(), Mode::Tracking) << f.message();
  EXPECT_THAT(f.message(), HasSubstr("tracking plan 42 ('stand') with centroidal_mpc"));
  EXPECT_EQ(f.supervisor->active(), &plan);
  EXPECT_GT(f.supervisor->status().solve_time, 0.0);
  EXPECT_NEAR(f.supervisor->command().q_des[1], q[7 + 1], 1e-9);
  f.run(0.45);  // 0.3 plan + 0.1 hold
  EXPECT_EQ(f.mode(), Mode::Standing);
  EXPECT_THAT(f.message(), HasSubstr("plan 42 finished"));
  EXPECT_EQ(f.supervisor->active(), nullptr);
}

// Safe starts (docs/control.md): an upside-down robot, or one far from the plan's first pose,
// never starts the plan; each refusal is named in the status and counted once.
TEST(Supervisor, APlanStartsOnlyUprightAndNearItsFirstPose) {
  Fixture f;
  f.run(0.3);
  const Plan plan(testing::standing_trajectory(f.robot, f.state.q, 0.3, 0.01), f.robot.config, {},
                  5);
  f.supervisor->set_plan(&plan);
  RobotState upside_down = f.state;
  const Quat flipped(Eigen::AngleAxisd(M_PI, Vec3::UnitX()));
  upside_down.q.segment<4>(3) = flipped.coeffs();
  upside_down.q[2] = 0.05;  // lying on its back, as in issue 23
  for (double t = 0; t < 0.5; t += kDt) f.tick(0.0, &upside_down);
  EXPECT_EQ(f.mode(), Mode::Standing) << f.message();
  EXPECT_THAT(std::string(f.supervisor->status().start_refusal.data()),
              HasSubstr("robot not upright (tilt 3.14 rad"));
  EXPECT_THAT(f.message(), HasSubstr("plan 5 start refused"));
  EXPECT_EQ(f.supervisor->status().start_refusals, 1u) << "one refusal episode, not one per tick";
  RobotState away = f.state;
  away.q[0] += 0.5;
  for (double t = 0; t < 0.2; t += kDt) f.tick(0.0, &away);
  EXPECT_EQ(f.mode(), Mode::Standing);
  EXPECT_THAT(std::string(f.supervisor->status().start_refusal.data()),
              HasSubstr("robot 0.500 m from the plan's first pose (> 0.150)"));
  f.run(0.05);  // back in place: auto_start starts it
  EXPECT_EQ(f.mode(), Mode::Tracking) << f.message();
  EXPECT_EQ(f.supervisor->status().start_refusal[0], '\0');
}

struct RefusingGate final : StartGate {
  bool open = false;
  int asked = 0;
  bool admit(const Plan&, char* why, std::size_t size) override {
    ++asked;
    if (open) return true;
    std::snprintf(why, size, "gateway not healthy (test)");
    return false;
  }
};

// A requested start that the gate refuses is consumed: once the gate opens, the plan still
// waits for a new request (the robot never starts a plan on its own).
TEST(Supervisor, ARefusedStartRequestIsNotKeptForLater) {
  ControlConfig config = default_control_config(testing::mini_cheetah().config);
  config.supervisor.auto_start = false;
  Fixture f(config);
  RefusingGate gate;
  f.supervisor->set_start_gate(&gate);
  f.run(0.3);
  const Plan plan(testing::standing_trajectory(f.robot, f.state.q, 0.3, 0.01), f.robot.config, {},
                  8);
  f.supervisor->set_plan(&plan);
  f.run(0.2);
  EXPECT_EQ(gate.asked, 0) << "nobody asked for a start";
  f.supervisor->request_start();
  f.run(0.1);
  EXPECT_EQ(gate.asked, 1);
  EXPECT_EQ(f.mode(), Mode::Standing);
  EXPECT_THAT(std::string(f.supervisor->status().start_refusal.data()),
              HasSubstr("gateway not healthy"));
  gate.open = true;
  f.run(0.3);
  EXPECT_EQ(f.mode(), Mode::Standing) << "started without a new request";
  f.supervisor->request_start();
  f.run(0.05);
  EXPECT_EQ(f.mode(), Mode::Tracking) << f.message();
}

std::filesystem::path fresh_record(const char* name) {
  const auto dir =
      std::filesystem::temp_directory_path() / fmt::format("mato_executed_{}_{}", name, ::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir / "executed";
}

TEST(ExecutedPlans, AnIdIsExecutedOnceAcrossRestarts) {
  const auto file = fresh_record("restart");
  {
    ExecutedPlans record(file);
    EXPECT_EQ(record.problem(), "");
    EXPECT_EQ(record.record(7), "");
    EXPECT_THAT(record.record(7), HasSubstr("plan 7 was already executed"));
  }
  ExecutedPlans after(file);  // a restarted controller
  EXPECT_TRUE(after.contains(7));
  EXPECT_THAT(after.record(7), HasSubstr("already executed"));
  EXPECT_EQ(after.record(8), "");
  EXPECT_EQ(ExecutedPlans(file).size(), 2u);
}

TEST(ExecutedPlans, AnUnreadableOrUnwritableRecordRefusesEveryStart) {
  const auto file = fresh_record("bad");
  std::ofstream(file) << ExecutedPlans::kKind << "\nseven\n";
  ExecutedPlans garbled(file);
  EXPECT_THAT(garbled.problem(), HasSubstr("'seven' is not a plan id"));
  EXPECT_THAT(garbled.record(9), HasSubstr("unreadable"));
  ExecutedPlans nowhere(file.parent_path() / "missing" / "executed");
  EXPECT_EQ(nowhere.problem(), "");  // no record yet: nothing executed
  EXPECT_THAT(nowhere.record(9), HasSubstr("cannot be written"));
  EXPECT_FALSE(nowhere.contains(9));
}

// The disk says the directory's fsync failed (an injected ::fsync that fails on directories only,
// as a failing disk or a full journal does): the rename may not survive a power cut, so the
// plan must not start.
TEST(ExecutedPlans, AFailedDirectoryFsyncRefusesTheStart) {
  const auto file = fresh_record("directory_fsync");
  int directory_syncs = 0;
  ExecutedPlans record(file, [&](int fd) {
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
      ++directory_syncs;
      errno = EIO;
      return -1;
    }
    return ::fsync(fd);
  });
  const std::string refused = record.record(9);
  EXPECT_THAT(refused, HasSubstr("the executed-plan record cannot be written"));
  EXPECT_THAT(refused, HasSubstr("the fsync of its directory " + file.parent_path().string() +
                                 " failed: " + std::strerror(EIO)));
  EXPECT_FALSE(record.contains(9));
  EXPECT_EQ(directory_syncs, 1);
  EXPECT_TRUE(
      ExecutedPlans(file).contains(9));  // renamed all the same: a restart refuses it (fail safe)
  ExecutedPlans healthy(fresh_record("directory_fsync_ok"));
  EXPECT_EQ(healthy.record(9), "");
}

TEST(Supervisor, APlanThatDoesNotStartAtZeroRunsOverItsOwnTimes) {
  Fixture f;
  f.run(0.3);
  motion::Trajectory traj = testing::standing_trajectory(f.robot, f.state.q, 0.3, 0.01);
  for (auto& k : traj.knots) k.time += 5.0;
  const Plan plan(traj, f.robot.config, {}, 3);
  f.supervisor->set_plan(&plan);
  f.run(0.15);
  ASSERT_EQ(f.mode(), Mode::Tracking) << f.message();
  EXPECT_GE(f.supervisor->status().plan_time, 5.0);
  EXPECT_LT(f.supervisor->status().plan_time, 5.16);  // started at once: already at its first pose
  f.run(0.45);                                        // 0.3 s of plan + 0.1 s hold: over
  EXPECT_EQ(f.mode(), Mode::Standing) << f.message();
}

// A clip from a running gait (the canter starts at 1 m/s) cannot start from a stand: refused on
// the robot; in simulation, with flying_start, taken at once from a spawn in its first state.
motion::Trajectory moving_trajectory(const model::Robot& robot, const ConfigVector& q) {
  motion::Trajectory traj = testing::standing_trajectory(robot, q, 0.3, 0.01);
  for (auto& k : traj.knots) k.v[0] = 1.0;
  return traj;
}

TEST(Supervisor, APlanThatStartsMovingIsRefusedFromAStand) {
  Fixture f;
  f.run(0.3);
  const Plan plan(moving_trajectory(f.robot, f.state.q), f.robot.config, {}, 7);
  f.supervisor->set_plan(&plan);
  f.tick();
  EXPECT_EQ(f.mode(), Mode::Standing);
  EXPECT_THAT(f.message(), HasSubstr("plan 7 refused: it starts moving at 1.00 m/s"));
  EXPECT_EQ(f.supervisor->pending(), nullptr);
  f.run(0.5);
  EXPECT_EQ(f.mode(), Mode::Standing);
  EXPECT_EQ(f.supervisor->active(), nullptr);
}

TEST(Supervisor, FlyingStartTracksAtOnceFromThePlansFirstState) {
  ControlConfig config = default_control_config(testing::mini_cheetah().config);
  config.supervisor.flying_start = true;
  Fixture f(config);
  const Plan plan(moving_trajectory(f.robot, f.state.q), f.robot.config, {}, 8);
  f.supervisor->set_plan(&plan);
  f.state.v[0] = 1.05;  // spawned into the plan's first state
  f.tick();
  EXPECT_EQ(f.mode(), Mode::Tracking) << f.message();
  EXPECT_EQ(f.supervisor->active(), &plan);
  // A robot at rest is not in that state: refused, standing.
  Fixture g(config);
  g.run(0.3);
  g.supervisor->set_plan(&plan);
  g.tick();
  EXPECT_EQ(g.mode(), Mode::Standing);
  EXPECT_THAT(g.message(),
              HasSubstr("plan 8 refused: a flying start needs the robot in its first state"));
  EXPECT_EQ(g.supervisor->pending(), nullptr);
}

TEST(Supervisor, NanStateHoldsTheLastSafeCommandThenDampsThenStandsAgain) {
  Fixture f;
  f.run(0.3);
  const Plan plan(testing::standing_trajectory(f.robot, f.state.q, 2.0, 0.01), f.robot.config, {},
                  7);
  f.supervisor->set_plan(&plan);
  f.run(0.5);
  ASSERT_EQ(f.mode(), Mode::Tracking);
  const JointCommand safe = f.supervisor->command();

  RobotState bad = f.state;
  bad.v[8] = std::numeric_limits<double>::quiet_NaN();
  f.tick(0.0, &bad);
  EXPECT_EQ(f.mode(), Mode::Fault);
  EXPECT_THAT(f.message(), HasSubstr("NaN"));
  EXPECT_EQ(f.supervisor->command().tau_ff, safe.tau_ff);
  // A short glitch: tracking resumes.
  f.tick();
  EXPECT_EQ(f.mode(), Mode::Tracking) << f.message();
  EXPECT_THAT(f.message(), HasSubstr("recovered"));
  EXPECT_EQ(f.supervisor->active(), &plan);

  // A long one: damping, then the plan is aborted and the robot stands.
  for (int i = 0; i < 40; ++i) f.tick(0.0, &bad);
  EXPECT_EQ(f.mode(), Mode::Damping);
  EXPECT_EQ(f.supervisor->command().kp.maxCoeff(), 0.0);
  EXPECT_EQ(f.supervisor->command().kd[0], f.config.supervisor.damping_kd);
  EXPECT_EQ(f.supervisor->command().tau_ff.cwiseAbs().maxCoeff(), 0.0);
  f.tick();
  EXPECT_EQ(f.mode(), Mode::Standing);
  EXPECT_THAT(f.message(), HasSubstr("plan aborted"));
  EXPECT_EQ(f.supervisor->active(), nullptr);
  EXPECT_EQ(f.supervisor->status().faults, 2u);
}

TEST(Supervisor, StaleStateAndUnnormalisedQuaternionAreFaults) {
  Fixture f;
  f.run(0.1);
  f.tick(0.5);  // the newest state is 0.5 s old
  EXPECT_EQ(f.mode(), Mode::Fault);
  EXPECT_THAT(f.message(), HasSubstr("stale"));
  f.tick();
  EXPECT_EQ(f.mode(), Mode::Standing);
  RobotState bad = f.state;
  bad.q[6] = 2.0;
  f.tick(0.0, &bad);
  EXPECT_THAT(f.message(), HasSubstr("quaternion"));
  f.tick();
  // A sample rejected upstream (the DDS validation) is a fault with its reason.
  f.now += kDt;
  f.supervisor->update(f.now, &f.state, 0.0, "RobotState.joints.position[7] is NaN");
  EXPECT_EQ(f.mode(), Mode::Fault);
  EXPECT_THAT(f.message(), HasSubstr("RobotState.joints.position[7] is NaN"));
  EXPECT_TRUE(f.supervisor->command().all_finite());
  f.tick();
  EXPECT_EQ(f.mode(), Mode::Standing);
}

// A plan already waiting when the first state arrives (a latched trajectory, a lock-step
// simulator): the stand still starts from the measured joints, not from the idle command.
TEST(Supervisor, PlanWaitingBeforeTheFirstStateRampsFromTheMeasuredJoints) {
  Fixture f;
  JointVector start = Eigen::Map<const JointVector>(f.robot.config.standing_joints.data());
  start[1] += 0.2;
  ConfigVector q0 = f.state.q;
  q0.tail<kNumJoints>() = start;
  const Plan plan(testing::standing_trajectory(f.robot, q0, 1.0, 0.01), f.robot.config, {}, 4);
  f.supervisor->set_plan(&plan);
  f.state.q.tail<kNumJoints>().setConstant(0.5);
  const JointCommand first = f.tick();
  EXPECT_EQ(f.mode(), Mode::Standing);
  EXPECT_LT((first.q_des - f.state.q.tail<kNumJoints>()).cwiseAbs().maxCoeff(), 1e-3);
  f.run(0.25);
  EXPECT_LT((f.supervisor->command().q_des - start).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_FALSE(f.supervisor->status().qp_ran);  // nothing tracked yet
}

TEST(Supervisor, FailingQpFallsBackThenAbortsThePlan) {
  ControlConfig c = default_control_config(testing::mini_cheetah().config);
  c.centroidal_mpc.mpc.qp.max_iterations = 1;  // any active constraint makes the solve fail
  c.centroidal_mpc.mpc.friction = 0.05;
  Fixture f(c);
  f.run(0.3);
  const Plan plan(testing::standing_trajectory(f.robot, f.state.q, 2.0, 0.01), f.robot.config, {},
                  9);
  f.supervisor->set_plan(&plan);
  f.run(0.3);
  EXPECT_EQ(f.supervisor->status().qp_failures, 0u);
  // The robot is shoved: the MPC wants sideways forces the tiny friction cone refuses.
  f.state.v.head<3>() << 1.0, 1.0, 0.0;
  f.run(0.02);
  EXPECT_EQ(f.mode(), Mode::Fault) << f.message();
  EXPECT_THAT(f.message(), HasSubstr("QP"));
  EXPECT_NE(f.supervisor->status().qp_status, qp::Status::Solved);
  EXPECT_GE(f.supervisor->status().qp_failures, 1u);
  EXPECT_TRUE(f.supervisor->status().qp_ran);
  f.run(0.1);
  EXPECT_EQ(f.mode(), Mode::Standing) << f.message();
  EXPECT_THAT(f.message(), HasSubstr("plan aborted"));
}

TEST(Supervisor, EstopDampsAndReleaseStands) {
  Fixture f;
  f.run(0.1);
  f.supervisor->set_estop(true);
  f.tick();
  EXPECT_EQ(f.mode(), Mode::Damping);
  EXPECT_THAT(f.message(), HasSubstr("e-stop"));
  f.supervisor->set_estop(false);
  f.tick();
  EXPECT_EQ(f.mode(), Mode::Standing);
}

TEST(Plan, RefusesAnotherRobotOtherJointsAndBadTrajectories) {
  const model::Robot& robot = testing::mini_cheetah();
  motion::Trajectory traj =
      testing::standing_trajectory(robot, testing::standing_configuration(robot), 0.2, 0.01);
  motion::Trajectory other = traj;
  other.robot = "a1";
  EXPECT_THAT([&] { Plan(other, robot.config); },
              ::testing::ThrowsMessage<Error>(
                  HasSubstr("made for robot 'a1', this controller drives 'mini_cheetah'")));
  std::vector<std::string> names = robot.config.joint_order();
  names.pop_back();
  EXPECT_THAT(
      [&] { Plan(traj, robot.config, names); },
      ::testing::ThrowsMessage<Error>(HasSubstr("names 11 joints, robot 'mini_cheetah' has 12")));
  names = robot.config.joint_order();
  std::swap(names[0], names[1]);
  EXPECT_THAT(
      [&] { Plan(traj, robot.config, names); },
      ::testing::ThrowsMessage<Error>(HasSubstr("joint_names[0] is 'FR_hip', expected 'FR_abad'")));
  motion::Trajectory nan = traj;
  nan.knots[3].v[4] = std::nan("");
  EXPECT_THAT([&] { Plan(nan, robot.config); },
              ::testing::ThrowsMessage<Error>(HasSubstr("knot 3")));
  motion::Trajectory one = traj;
  one.knots.resize(1);
  EXPECT_THAT([&] { Plan(one, robot.config); },
              ::testing::ThrowsMessage<Error>(HasSubstr("at least 2")));
  EXPECT_NO_THROW(Plan(traj, robot.config, robot.config.joint_order()));
}

TEST(Config, ParsesEveryControllerAndNamesBadFields) {
  const model::Robot& robot = testing::mini_cheetah();
  const ControlConfig c = parse_control_config(YamlNode::load_string(R"(
controller: convex_mpc
convex_mpc: {horizon: 12, weights: [1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0], swing: {kp: [100, 100, 50]}}
centroidal_mpc: {horizon: 10, time_step: 0.005, weights: {position: [1, 2, 3]}, normal_force: [5, 90], joint_targets: prediction}
touchdown: {enabled: false}
supervisor: {hold_time: 0.1, stand_gains: {kp: [1, 2, 3], kd: [0.1, 0.2, 0.3]}}
)",
                                                                     "test.yaml"),
                                               robot.config);
  EXPECT_EQ(c.kind, ControllerKind::ConvexMpc);
  EXPECT_EQ(c.convex_mpc.mpc.horizon, 12);
  EXPECT_EQ(c.convex_mpc.swing.kp.z(), 50.0);
  EXPECT_EQ(c.centroidal_mpc.mpc.horizon, 10);
  EXPECT_EQ(c.centroidal_mpc.mpc.position_weight.z(), 3.0);
  EXPECT_EQ(c.centroidal_mpc.mpc.min_normal_force, 5.0);
  EXPECT_EQ(c.centroidal_mpc.joint_targets, JointTargets::Prediction);
  EXPECT_FALSE(c.touchdown.enabled);
  EXPECT_EQ(c.supervisor.stand_gains.kd[2], 0.3);
  EXPECT_EQ(c.joint_pd.gains.kp[0], robot.config.kp[0]);  // default from the robot YAML
  EXPECT_EQ(std::string(make_controller(robot, c)->name()), "convex_mpc");

  const auto error_of = [&](const std::string& text) {
    try {
      parse_control_config(YamlNode::load_string(text, "bad.yaml"), robot.config);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of("controller: wbc\n"), HasSubstr("bad.yaml:1"));
  EXPECT_THAT(error_of("controller: wbc\n"), HasSubstr("unknown controller 'wbc'"));
  EXPECT_THAT(error_of("centroidal_mpc:\n  horizn: 5\n"), HasSubstr("horizn"));
  EXPECT_THAT(error_of("centroidal_mpc:\n  horizon: 0\n"), HasSubstr("centroidal_mpc.horizon"));
  EXPECT_THAT(error_of("convex_mpc:\n  weights: [1, 2]\n"), HasSubstr("convex_mpc.weights"));
  EXPECT_THAT(error_of("centroidal_mpc:\n  normal_force: [50, 10]\n"), HasSubstr("0 <= min < max"));
  EXPECT_THAT(error_of("centroidal_mpc:\n  joint_targets: mpc\n"),
              HasSubstr("expected 'plan' or 'prediction'"));
}

}  // namespace
}  // namespace mato::control
