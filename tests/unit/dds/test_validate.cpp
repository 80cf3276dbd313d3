// Validation of received samples: valid ones pass, each kind of fault gives one sentence that
// names the field, and Reader::take_valid drops bad samples instead of handing them on.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "dds_test_env.hpp"
#include "mato/dds/reader.hpp"
#include "mato/dds/topics.hpp"
#include "mato/dds/validate.hpp"
#include "mato/dds/writer.hpp"

namespace mato::dds {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <typename T> T zeroed() {
  T msg;
  std::memset(&msg, 0, sizeof msg);
  return msg;
}

mato_msg_RobotState valid_state() {
  auto msg = zeroed<mato_msg_RobotState>();
  msg.header.stamp_ns = 1;
  msg.base.orientation[3] = 1.0;
  msg.imu.orientation[3] = 1.0;
  return msg;
}

Sample<mato_msg_Trajectory> valid_trajectory(std::uint32_t knots) {
  Sample<mato_msg_Trajectory> sample;
  resize(sample->knots, knots);
  for (std::uint32_t i = 0; i < knots; ++i) {
    sample->knots._buffer[i].time_ns = 10'000'000LL * i;
    sample->knots._buffer[i].base.orientation[3] = 1.0;
  }
  return sample;
}

Sample<mato_msg_PlanRequest> valid_request() {
  Sample<mato_msg_PlanRequest> sample;
  assign(sample->motion, "trot");
  assign(sample->robot, "mini_cheetah");
  sample->duration_ns = 2'400'000'000LL;
  sample->options.time_step_ns = 10'000'000LL;
  sample->options.friction = 0.6;
  sample->options.consensus_iterations = 3;
  sample->initial_pose.has_position = true;
  sample->initial_pose.has_rpy = true;
  resize(sample->contacts[0].stance, 2);
  sample->contacts[0].stance._buffer[0] = {0, 500'000'000};
  sample->contacts[0].stance._buffer[1] = {800'000'000, 2'400'000'000LL};
  sample->gravity[2] = -9.81;
  return sample;
}

TEST(Validate, AcceptsWellFormedSamples) {
  EXPECT_EQ(validate(valid_state()), std::nullopt);
  EXPECT_EQ(validate(valid_trajectory(240).get()), std::nullopt);
  EXPECT_EQ(validate(valid_request().get()), std::nullopt);
  auto command = zeroed<mato_msg_JointCommand>();
  command.kp[0] = 20.0;
  EXPECT_EQ(validate(command), std::nullopt);
}

TEST(Validate, NamesTheNaNJoint) {
  auto msg = valid_state();
  msg.joints.position[7] = kNaN;
  EXPECT_EQ(validate(msg), "RobotState.joints.position[7] is NaN");
  EXPECT_THROW(ensure_valid(msg), Error);
}

TEST(Validate, NamesInfinitiesWithTheirSign) {
  auto msg = valid_state();
  msg.imu.angular_velocity[2] = -kInf;
  EXPECT_EQ(validate(msg), "RobotState.imu.angular_velocity[2] is -Inf");
  auto command = zeroed<mato_msg_JointCommand>();
  command.tau_ff[11] = kInf;
  EXPECT_EQ(validate(command), "JointCommand.tau_ff[11] is +Inf");
}

TEST(Validate, RejectsAQuaternionThatIsNotUnit) {
  auto msg = valid_state();
  msg.base.orientation[3] = 0.5;
  EXPECT_EQ(validate(msg),
            "RobotState.base.orientation has norm 0.5, expected a unit quaternion (x y z w)");
  msg.base_source = mato_msg_BASE_UNKNOWN;  // base fields then carry no meaning
  EXPECT_EQ(validate(msg), std::nullopt);
}

TEST(Validate, RejectsNegativeGainsAndBadEnums) {
  auto command = zeroed<mato_msg_JointCommand>();
  command.kd[4] = -0.5;
  EXPECT_EQ(validate(command), "JointCommand.kd[4] = -0.5 is negative");
  command.kd[4] = 0.5;
  command.leg_mode[2] = static_cast<mato_msg_LegMode>(7);
  EXPECT_EQ(validate(command), "JointCommand.leg_mode[2] = 7 is not a valid enumerator");
  auto state = valid_state();
  state.base_source = static_cast<mato_msg_BaseSource>(3);
  EXPECT_EQ(validate(state), "RobotState.base_source = 3 is not a valid enumerator");
}

TEST(Validate, RejectsKnotsNotIncreasingInTime) {
  auto trajectory = valid_trajectory(240);
  trajectory->knots._buffer[12].time_ns = trajectory->knots._buffer[11].time_ns;
  EXPECT_EQ(validate(trajectory.get()),
            "Trajectory.knots[12].time_ns = 110000000 is not after knots[11].time_ns = 110000000");
  auto first = valid_trajectory(2);
  first->knots._buffer[0].time_ns = -5;
  EXPECT_EQ(validate(first.get()), "Trajectory.knots[0].time_ns = -5 ns is negative");
}

TEST(Validate, RejectsEmptyAndOverlongKnotLists) {
  EXPECT_EQ(validate(valid_trajectory(0).get()), "Trajectory.knots is empty");
  auto too_long = valid_trajectory(mato_msg_MAX_KNOTS + 1);
  EXPECT_EQ(validate(too_long.get()), "Trajectory.knots has 1025 elements, at most 1024 allowed");
}

TEST(Validate, NamesTheBadFieldInsideAKnot) {
  auto trajectory = valid_trajectory(240);
  trajectory->knots._buffer[100].contact_force[2][1] = kNaN;
  EXPECT_EQ(validate(trajectory.get()), "Trajectory.knots[100].contact_force[2][1] is NaN");
  trajectory->knots._buffer[100].contact_force[2][1] = 0.0;
  trajectory->knots._buffer[3].base.orientation[0] = 1.0;  // norm sqrt(2)
  EXPECT_EQ(validate(trajectory.get())
                .value()
                .rfind("Trajectory.knots[3].base.orientation has norm 1.414", 0),
            0u);
}

TEST(Validate, ChecksTheJointNameCount) {
  auto trajectory = valid_trajectory(2);
  resize(trajectory->joint_names, 11);
  for (std::uint32_t i = 0; i < 11; ++i)
    assign(trajectory->joint_names._buffer[i], fmt::format("j{}", i));
  EXPECT_EQ(validate(trajectory.get()),
            "Trajectory.joint_names has 11 entries, expected 12 (or none)");
  resize(trajectory->joint_names, 12);
  assign(trajectory->joint_names._buffer[11], "j3");
  EXPECT_EQ(validate(trajectory.get()), "Trajectory.joint_names[11] 'j3' repeats joint_names[3]");
  assign(trajectory->joint_names._buffer[11], "j11");
  EXPECT_EQ(validate(trajectory.get()), std::nullopt);
}

TEST(Validate, ChecksThePlanRequest) {
  auto request = valid_request();
  request->contacts[0].stance._buffer[1].start_ns = 400'000'000;
  EXPECT_EQ(
      validate(request.get()),
      "PlanRequest.contacts[0].stance[1].start_ns = 400000000 does not come after the previous "
      "interval's end 500000000 (FR leg)");
  request = valid_request();
  request->options.time_step_ns = 1'000'000;  // 2401 knots
  EXPECT_EQ(
      validate(request.get()),
      "PlanRequest.options.time_step_ns = 1000000 gives 2401 knots over 2400000000 ns, at most 1024 fit");
  request = valid_request();
  request->initial_pose.has_rpy = false;
  EXPECT_EQ(validate(request.get()),
            "PlanRequest.initial_pose.has_rpy is false: the initial pose needs an orientation");
  request = valid_request();
  resize(request->terrain.inclines, 1);
  request->terrain.inclines._buffer[0].angle = 2.0;
  EXPECT_EQ(validate(request.get()),
            "PlanRequest.terrain.inclines[0].angle = 2 rad is not inside (-pi/2, pi/2)");
  request = valid_request();
  request->final_pose.has_joints = true;
  request->final_pose.joints[5] = kNaN;
  EXPECT_EQ(validate(request.get()), "PlanRequest.final_pose.joints[5] is NaN");
  request = valid_request();
  request->motion[0] = '\0';
  EXPECT_EQ(validate(request.get()), "PlanRequest.motion is empty");
  request = valid_request();
  request->options.has_force_rate = true;
  request->options.force_rate = -3.0;
  EXPECT_EQ(validate(request.get()),
            "PlanRequest.options.force_rate = -3 N/s is negative (0: none)");
  request->options.force_rate = kNaN;
  EXPECT_EQ(validate(request.get()), "PlanRequest.options.force_rate is NaN");
  request->options.has_force_rate = false;
  request->options.force_rate = 4000.0;
  EXPECT_EQ(validate(request.get()),
            "PlanRequest.options.force_rate = 4000 but has_force_rate is false: set the flag or "
            "send 0");
  request = valid_request();
  request->options.has_swing_clearance = true;
  request->options.swing_clearance = 0.3;
  EXPECT_EQ(validate(request.get()),
            "PlanRequest.options.swing_clearance = 0.3 m is outside [0, 0.2]");
  request->options.swing_clearance = kNaN;
  EXPECT_EQ(validate(request.get()), "PlanRequest.options.swing_clearance is NaN");
  request->options.has_swing_clearance = false;
  request->options.swing_clearance = 0.01;
  EXPECT_EQ(validate(request.get()),
            "PlanRequest.options.swing_clearance = 0.01 but has_swing_clearance is false: set the "
            "flag or send 0");
  // Both tracking-weight sets are checked alike, and the message names the set.
  for (const auto& [set, name] :
       {std::pair{&mato_msg_PlanOptions::wholebody_tracking, "wholebody_tracking"},
        std::pair{&mato_msg_PlanOptions::first_iteration_tracking, "first_iteration_tracking"}}) {
    SCOPED_TRACE(name);
    const std::string field = std::string("PlanRequest.options.") + name;
    request = valid_request();
    (request->options.*set).has_weight[3] = true;
    (request->options.*set).weight[3] = -10.0;
    EXPECT_EQ(validate(request.get()),
              field + ".weight[3] = -10 is negative (the feet_swing weight)");
    request = valid_request();
    (request->options.*set).weight[0] = kNaN;
    EXPECT_EQ(validate(request.get()), field + ".weight[0] is NaN");
    request = valid_request();
    (request->options.*set).weight[2] = 5.0;  // a weight without its flag would be dropped
    EXPECT_EQ(validate(request.get()),
              field +
                  ".weight[2] = 5 but has_weight[2] is false (the angular_momentum "
                  "weight): set the flag or send 0");
  }
}

TEST(Validate, ChecksStatusRangesAndTermination) {
  Sample<mato_msg_PlanStatus> status;
  status->max_iterations = 3;
  status->progress = 1.5;
  EXPECT_EQ(validate(status.get()), "PlanStatus.progress = 1.5 is outside [0, 1]");
  status->progress = 0.5;
  status->iteration = 4;
  EXPECT_EQ(validate(status.get()), "PlanStatus.iteration = 4 is above max_iterations = 3");
  status->iteration = 2;
  std::memset(status->error, 'x', sizeof status->error);
  EXPECT_EQ(validate(status.get()), "PlanStatus.error is not NUL-terminated within 256 bytes");

  auto controller = zeroed<mato_msg_ControllerStatus>();
  controller.com_error = -1e-3;
  EXPECT_EQ(validate(controller), "ControllerStatus.com_error = -0.001 is outside [0, 100000]");
  auto stop = zeroed<mato_msg_EStop>();
  EXPECT_EQ(validate(stop), "EStop.source is empty");
}

// Every numeric field of a status has a range, and a rejection names the field and the range
// (issue 23: statuses were only checked for NaN and sign, so a 1e300 error or a 2^64 - 1 counter
// reached the start gate, mato-cen and the CLI).
TEST(Validate, StatusNumbersOutsideTheirRanges) {
  auto controller = zeroed<mato_msg_ControllerStatus>();
  EXPECT_EQ(validate(controller), std::nullopt);
  controller.com_error = 1e300;
  EXPECT_EQ(validate(controller), "ControllerStatus.com_error = 1e+300 is outside [0, 100000]");
  controller.com_error = 0.01;
  controller.orientation_error = 4.0;
  EXPECT_EQ(validate(controller),
            "ControllerStatus.orientation_error = 4 is outside [0, 3.141592653589793]");
  controller.orientation_error = 0.1;
  controller.qp_iterations = kMaxQpIterations + 1;
  EXPECT_EQ(validate(controller),
            "ControllerStatus.qp_iterations = 1000001 is outside [0, 1000000]");
  controller.qp_iterations = 12;
  controller.qp_status = static_cast<mato_msg_QpStatus>(9);
  EXPECT_EQ(validate(controller), "ControllerStatus.qp_status = 9 is not a valid enumerator");
  controller.qp_status = mato_msg_QP_SOLVED;
  controller.overruns = ~std::uint64_t{0};
  EXPECT_EQ(validate(controller),
            "ControllerStatus.overruns = 18446744073709551615 is outside [0, 9007199254740992]");
  controller.overruns = 3;
  controller.plan_time_ns = kMaxStatusNs + 1;
  EXPECT_EQ(
      validate(controller),
      "ControllerStatus.plan_time_ns = 31536000000000001 ns is outside [0, 31536000000000000]");
  controller.plan_time_ns = 0;
  controller.intruders = kMaxStatusCount + 1;
  EXPECT_EQ(validate(controller),
            "ControllerStatus.intruders = 9007199254740993 is outside [0, 9007199254740992]");
  controller.intruders = 1;
  std::memset(controller.intruder, 'x', sizeof controller.intruder);
  EXPECT_NE(validate(controller), std::nullopt) << "an unterminated intruder";

  auto gateway = zeroed<mato_msg_GatewayStatus>();
  EXPECT_EQ(validate(gateway), std::nullopt);
  gateway.spi_zero_replies = kMaxStatusCount + 1;
  EXPECT_EQ(validate(gateway),
            "GatewayStatus.spi_zero_replies = 9007199254740993 is outside [0, 9007199254740992]");
  gateway.spi_zero_replies = 0;
  gateway.loop_latency_max_ns = 20'000;
  gateway.loop_latency_mean_ns = 30'000;  // a mean above the window's maximum
  EXPECT_EQ(validate(gateway),
            "GatewayStatus.loop_latency_mean_ns = 30000 ns is outside [0, 20000]");
  gateway.loop_latency_mean_ns = 5'000;
  gateway.loop_work_max_ns = kMaxStatusNs + 1;
  EXPECT_EQ(
      validate(gateway),
      "GatewayStatus.loop_work_max_ns = 31536000000000001 ns is outside [0, 31536000000000000]");
  gateway.loop_work_max_ns = 0;
  gateway.last_command_age_ns = std::numeric_limits<std::int64_t>::max();  // before any command
  EXPECT_EQ(validate(gateway), std::nullopt);

  Sample<mato_msg_PlanStatus> plan;
  EXPECT_EQ(validate(plan.get()), std::nullopt);
  plan->max_iterations = 65;
  EXPECT_EQ(validate(plan.get()), "PlanStatus.max_iterations = 65 is outside [0, 64]");
  plan->max_iterations = 8;
  plan->residuals.am = 1e200;
  EXPECT_EQ(validate(plan.get()), "PlanStatus.residuals.am = 1e+200 is outside [0, 1000000000000]");
  plan->residuals.am = 0.5;
  plan->residuals.inertia = std::nan("");
  EXPECT_EQ(validate(plan.get()), "PlanStatus.residuals.inertia is NaN");
  plan->residuals.inertia = 0.25;
  EXPECT_EQ(validate(plan.get()), std::nullopt);
  resize(plan->iterations, 1);
  plan->iterations._buffer[0] = {1, 0.1, 1e9, {}, true};
  EXPECT_EQ(validate(plan.get()),
            "PlanStatus.iterations[0].wbd_solve_time_s = 1000000000 is outside [0, 31536000]");
  plan->iterations._buffer[0].wbd_solve_time_s = 0.2;
  plan->iterations._buffer[0].iteration = 0;
  EXPECT_EQ(validate(plan.get()), "PlanStatus.iterations[0].iteration = 0 is outside [1, 64]");
  plan->iterations._buffer[0].iteration = 1;
  plan->queue_position = kMaxPlannerLoad;
  EXPECT_EQ(validate(plan.get()), "PlanStatus.queue_position = 10001 is outside [0, 10000]");
  plan->queue_position = 2;
  plan->attempt = kMaxPlanAttempt + 1;
  EXPECT_EQ(validate(plan.get()), "PlanStatus.attempt = 1001 is outside [0, 1000]");
  plan->attempt = 0;
  plan->elapsed_s = -1.0;
  EXPECT_EQ(validate(plan.get()), "PlanStatus.elapsed_s = -1 is outside [0, 31536000]");

  Sample<mato_msg_WorkerStatus> worker;
  std::strcpy(worker->worker, "w");
  worker->heartbeat_period_s = 0.5;
  EXPECT_EQ(validate(worker.get()), std::nullopt);
  worker->heartbeat_period_s = 1e9;
  EXPECT_EQ(validate(worker.get()),
            "WorkerStatus.heartbeat_period_s = 1000000000 is outside (0, 100] s");
  worker->heartbeat_period_s = 0.5;
  worker->iteration = 100;
  EXPECT_EQ(validate(worker.get()), "WorkerStatus.iteration = 100 is outside [0, 64]");

  Sample<mato_msg_SimStatus> sim;
  sim->real_time_factor = 1.0;
  sim->gravity[2] = -9.81;
  EXPECT_EQ(validate(sim.get()), std::nullopt);
  sim->gravity[2] = -1e300;
  EXPECT_EQ(validate(sim.get()), "SimStatus.gravity[2] = -1e+300 is beyond +-100");
  sim->gravity[2] = -9.81;
  sim->real_time_factor = 1e7;
  EXPECT_EQ(validate(sim.get()), "SimStatus.real_time_factor = 10000000 is outside [0, 1000000]");
  sim->real_time_factor = 1.0;
  sim->controls_handled = ~std::uint64_t{0};
  EXPECT_EQ(validate(sim.get()),
            "SimStatus.controls_handled = 18446744073709551615 is outside [0, 9007199254740992]");
}

TEST(Validate, ChecksConsensusReferences) {
  Sample<mato_msg_CentroidalReference> cen;
  cen->iteration = 1;
  resize(cen->knots, 3);
  for (std::uint32_t i = 0; i < 3; ++i) cen->knots._buffer[i].time_ns = i;
  EXPECT_EQ(validate(cen.get()), std::nullopt);
  cen->knots._buffer[1].ellipsoid_inertia[1] = 0.2;  // (0, 1) without (1, 0)
  EXPECT_EQ(
      validate(cen.get()),
      "CentroidalReference.knots[1].ellipsoid_inertia is not symmetric: (0, 1) = 0.2 but (1, 0) = 0");
  cen->iteration = 0;
  EXPECT_EQ(validate(cen.get()), "CentroidalReference.iteration is 0; iterations count from 1");

  Sample<mato_msg_WholeBodyReference> wbd;
  wbd->iteration = 2;
  resize(wbd->knots, 1);
  wbd->knots._buffer[0].base.orientation[3] = 1.0;
  wbd->knots._buffer[0].crb_inertia[0] = -0.1;
  EXPECT_EQ(validate(wbd.get()),
            "WholeBodyReference.knots[0].crb_inertia has a negative diagonal entry (0, 0) = -0.1");
}

// Finite but absurd: each range names the field, the element and the bound.
TEST(Validate, ConsensusReferencesOutsideTheirRanges) {
  Sample<mato_msg_CentroidalReference> cen;
  cen->iteration = 1;
  resize(cen->knots, 2);
  cen->knots._buffer[1].time_ns = 10;
  cen->knots._buffer[1].foot_position[2][0] = 1e300;
  EXPECT_EQ(validate(cen.get()),
            "CentroidalReference.knots[1].foot_position[2][0] = 1e+300 is beyond +-10000");
  cen->knots._buffer[1].foot_position[2][0] = 9999.0;  // inside
  cen->knots._buffer[0].contact_force[3][2] = 2e5;
  EXPECT_EQ(validate(cen.get()),
            "CentroidalReference.knots[0].contact_force[3][2] = 200000 is beyond +-100000");
  cen->knots._buffer[0].contact_force[3][2] = 100.0;
  cen->knots._buffer[0].ellipsoid_inertia[4] = 1e5;
  EXPECT_EQ(validate(cen.get()),
            "CentroidalReference.knots[0].ellipsoid_inertia[4] = 100000 is beyond +-10000");
  cen->knots._buffer[0].ellipsoid_inertia[4] = 0.1;
  EXPECT_EQ(validate(cen.get()), std::nullopt);

  Sample<mato_msg_WholeBodyReference> wbd;
  wbd->iteration = 2;
  resize(wbd->knots, 1);
  wbd->knots._buffer[0].base.orientation[3] = 1.0;
  EXPECT_EQ(validate(wbd.get()), std::nullopt);
  wbd->knots._buffer[0].joints.velocity[7] = -5e3;
  EXPECT_EQ(validate(wbd.get()),
            "WholeBodyReference.knots[0].joints.velocity[7] = -5000 is beyond +-1000");
  wbd->knots._buffer[0].joints.velocity[7] = 20.0;
  wbd->knots._buffer[0].base.linear_velocity[0] = 300.0;
  EXPECT_EQ(validate(wbd.get()),
            "WholeBodyReference.knots[0].base.linear_velocity[0] = 300 is beyond +-100");
  wbd->knots._buffer[0].base.linear_velocity[0] = 1.0;
  wbd->knots._buffer[0].angular_momentum[1] = 2e4;
  EXPECT_EQ(validate(wbd.get()),
            "WholeBodyReference.knots[0].angular_momentum[1] = 20000 is beyond +-10000");
}

class TakeValid : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test::use_loopback_profile("14"); }
  Participant participant{DomainConfig::from_environment()};
};

TEST_F(TakeValid, DropsBadSamplesAndKeepsGoodOnes) {
  test::PrivateTopic topic(topics::robot_state);
  const QosProfile keep_all = topic.qos.with_history_depth(0);
  Reader<mato_msg_RobotState> reader(participant, topic.spec(), keep_all);
  Writer<mato_msg_RobotState> writer(participant, topic.spec(), keep_all);
  ASSERT_TRUE(writer.wait_for_readers(1, 5 * test::kSecond));
  for (int i = 0; i < 6; ++i) {
    auto msg = valid_state();
    if (i % 2 == 1) msg.joints.velocity[i] = kNaN;  // what a broken sender might put on the wire
    writer.publish(msg);
  }
  std::vector<std::uint64_t> kept;
  const Nanoseconds deadline = monotonic_ns() + 5 * test::kSecond;
  while (kept.size() + reader.rejected_count() < 6 && monotonic_ns() < deadline) {
    reader.wait_for_data(test::kSecond / 10);
    for (const auto& r : reader.take_valid()) kept.push_back(r.data->header.seq);
  }
  EXPECT_EQ(kept, (std::vector<std::uint64_t>{1, 3, 5}));
  EXPECT_EQ(reader.rejected_count(), 3u);
}

}  // namespace
}  // namespace mato::dds
