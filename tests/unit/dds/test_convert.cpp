// Conversions between samples and mato::motion types: the layout against the conventions
// (written out by hand here), exact round trips, every shipped motion spec through a
// PlanRequest and back, and bad samples rejected with the field named.
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mato/dds/convert_plan.hpp"
#include "mato/dds/convert_robot.hpp"
#include "mato/dds/convert_trajectory.hpp"
#include "mato/dds/validate.hpp"
#include "mato/motion/motion_spec_yaml.hpp"

namespace mato::dds {
namespace {

using ::testing::HasSubstr;

motion::Trajectory random_trajectory(std::size_t knots, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  motion::Trajectory trajectory;
  trajectory.robot = "mini_cheetah";
  trajectory.motion = "twisting_jump";
  for (std::size_t k = 0; k < knots; ++k) {
    motion::TrajectoryKnot knot;
    knot.time = static_cast<double>(k) * 0.01;
    for (int i = 0; i < motion::kConfigSize; ++i) knot.q[i] = u(rng);
    const Quat o = Quat(u(rng), u(rng), u(rng), u(rng)).normalized();
    knot.q.segment<4>(3) = o.coeffs();  // x y z w
    for (int i = 0; i < motion::kVelocitySize; ++i) knot.v[i] = u(rng);
    for (int i = 0; i < kNumJoints; ++i) knot.tau[i] = u(rng);
    for (int i = 0; i < 6; ++i) knot.h[i] = u(rng);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (int i = 0; i < 3; ++i) {
        knot.forces(i, leg) = u(rng);
        knot.feet(i, leg) = u(rng);
      }
      knot.contacts[static_cast<std::size_t>(leg)] = u(rng) > 0.0;
    }
    for (int i = 0; i < 3; ++i) knot.com[i] = u(rng);
    trajectory.knots.push_back(knot);
  }
  return trajectory;
}

TEST(ConvertTrajectory, PutsEachQuantityWhereTheConventionsSay) {
  const motion::Trajectory trajectory = random_trajectory(3, 1);
  const auto msg = to_msg(trajectory, 42);
  EXPECT_EQ(msg->plan_id, 42u);
  EXPECT_STREQ(msg->robot, "mini_cheetah");
  EXPECT_STREQ(msg->motion, "twisting_jump");
  ASSERT_EQ(msg->knots._length, 3u);
  const motion::TrajectoryKnot& in = trajectory.knots[2];
  const mato_msg_TrajectoryKnot& out = msg->knots._buffer[2];
  EXPECT_EQ(out.time_ns, 20'000'000);
  EXPECT_EQ(out.base.position[2], in.q[2]);
  EXPECT_EQ(out.base.orientation[0], in.q[3]);   // x
  EXPECT_EQ(out.base.orientation[3], in.q[6]);   // w
  EXPECT_EQ(out.joints.position[0], in.q[7]);    // FR abad
  EXPECT_EQ(out.joints.position[11], in.q[18]);  // HL knee
  EXPECT_EQ(out.base.linear_velocity[1], in.v[1]);
  EXPECT_EQ(out.base.angular_velocity[0], in.v[3]);
  EXPECT_EQ(out.joints.velocity[5], in.v[11]);
  EXPECT_EQ(out.joints.effort[4], in.tau[4]);
  EXPECT_EQ(out.linear_momentum[2], in.h[2]);
  EXPECT_EQ(out.angular_momentum[0], in.h[3]);
  EXPECT_EQ(out.contact_force[3][2], in.forces(2, 3));  // HL, z
  EXPECT_EQ(out.foot_position[1][0], in.feet(0, 1));    // FL, x
  EXPECT_EQ(out.com[1], in.com[1]);
  EXPECT_EQ(out.in_contact[2], in.contacts[2]);
}

TEST(ConvertTrajectory, RoundTripsA240KnotPlan) {
  const motion::Trajectory trajectory = random_trajectory(240, 2);
  const std::vector<std::string> names = {"FR_abad", "FR_hip",  "FR_knee", "FL_abad",
                                          "FL_hip",  "FL_knee", "HR_abad", "HR_hip",
                                          "HR_knee", "HL_abad", "HL_hip",  "HL_knee"};
  const auto msg = to_msg(trajectory, 1, names);
  EXPECT_EQ(joint_names_of(msg.get()), names);
  const motion::Trajectory back = from_msg(msg.get());
  ASSERT_EQ(back.size(), trajectory.size());
  EXPECT_EQ(back.robot, trajectory.robot);
  EXPECT_EQ(back.motion, trajectory.motion);
  for (std::size_t k = 0; k < back.size(); ++k) {
    // Times are whole nanoseconds on the wire: k * 0.01 comes back within half a nanosecond.
    EXPECT_NEAR(back.knots[k].time, trajectory.knots[k].time, 0.5e-9) << k;
    motion::TrajectoryKnot expected = trajectory.knots[k];
    expected.time = back.knots[k].time;
    EXPECT_TRUE(back.knots[k] == expected) << "knot " << k;
  }
}

TEST(ConvertTrajectory, RefusesWhatDoesNotFit) {
  EXPECT_THROW(to_msg(random_trajectory(1025, 3), 1), Error);
  const std::vector<std::string> three = {"a", "b", "c"};
  EXPECT_THROW(to_msg(random_trajectory(2, 3), 1, three), Error);
  motion::Trajectory long_name = random_trajectory(2, 3);
  long_name.robot = std::string(64, 'r');
  EXPECT_THROW(to_msg(long_name, 1), Error);
}

TEST(ConvertTrajectory, RejectsABadSampleNamingTheField) {
  auto msg = to_msg(random_trajectory(5, 4), 1);
  msg->knots._buffer[3].com[2] = std::nan("");
  try {
    from_msg(msg.get());
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "Trajectory.knots[3].com[2] is NaN");
  }
}

TEST(ConvertRobot, StateRoundTripsAndFollowsTheLayout) {
  RobotStateData state;
  state.stamp = 123;
  state.seq = 9;
  state.base_source = BaseSource::Estimated;
  for (int i = 0; i < motion::kConfigSize; ++i) state.q[i] = 0.1 * i;
  state.q.segment<4>(3) = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized())).coeffs();
  for (int i = 0; i < motion::kVelocitySize; ++i) state.v[i] = -0.2 * i;
  for (int i = 0; i < kNumJoints; ++i) state.tau[i] = 1.5 * i;
  state.imu.orientation = Quat(Eigen::AngleAxisd(-0.7, Vec3::UnitZ()));
  state.imu.angular_velocity = Vec3(1, 2, 3);
  state.imu.linear_acceleration = Vec3(0, 0, 9.81);
  state.foot_contact = {true, false, false, true};
  state.sim_time = 2'500'000'001;
  for (int leg = 0; leg < kNumLegs; ++leg)
    state.foot_force.col(leg) = Vec3(leg, -0.5 * leg, 20.0 + leg);
  state.foot_force_source = ForceSource::Estimated;

  const mato_msg_RobotState msg = to_msg(state);
  EXPECT_EQ(msg.sim_time_ns, 2'500'000'001);
  EXPECT_EQ(msg.foot_force[2][1], -1.0) << "foot_force[leg][axis]";
  EXPECT_EQ(msg.foot_force[3][2], 23.0);
  EXPECT_EQ(msg.foot_force_source, mato_msg_FORCE_ESTIMATED);
  EXPECT_EQ(msg.base_source, mato_msg_BASE_ESTIMATED);
  EXPECT_EQ(msg.joints.position[3], state.q[10]);
  EXPECT_EQ(msg.joints.velocity[3], state.v[9]);
  EXPECT_EQ(msg.imu.orientation[3], state.imu.orientation.w());
  EXPECT_EQ(msg.imu.orientation[2], state.imu.orientation.z());

  const RobotStateData back = from_msg(msg);
  EXPECT_EQ(back.stamp, 123);
  EXPECT_EQ(back.seq, 9u);
  EXPECT_EQ(back.base_source, BaseSource::Estimated);
  EXPECT_EQ(back.q, state.q);
  EXPECT_EQ(back.v, state.v);
  EXPECT_EQ(back.tau, state.tau);
  EXPECT_EQ(back.imu.orientation.coeffs(), state.imu.orientation.coeffs());
  EXPECT_EQ(back.imu.angular_velocity, state.imu.angular_velocity);
  EXPECT_EQ(back.imu.linear_acceleration, state.imu.linear_acceleration);
  EXPECT_EQ(back.foot_contact, state.foot_contact);
  EXPECT_EQ(back.sim_time, state.sim_time);
  EXPECT_EQ(back.foot_force, state.foot_force);
  EXPECT_EQ(back.foot_force_source, ForceSource::Estimated);
}

TEST(ConvertRobot, BadSimTimeOrFootForceIsRejectedNamingTheField) {
  mato_msg_RobotState msg = to_msg(RobotStateData{});
  EXPECT_EQ(msg.foot_force_source, mato_msg_FORCE_NONE) << "by default no forces are claimed";
  msg.foot_force[1][2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(validate(msg), "RobotState.foot_force[1][2] is +Inf");
  msg.foot_force[1][2] = 0.0;
  msg.sim_time_ns = -1;
  EXPECT_EQ(validate(msg), "RobotState.sim_time_ns = -1 ns is negative");
  msg.sim_time_ns = 0;
  msg.foot_force_source = static_cast<mato_msg_ForceSource>(7);
  EXPECT_EQ(validate(msg), "RobotState.foot_force_source = 7 is not a valid enumerator");
}

TEST(ConvertRobot, CommandRoundTripsAndBadOnesAreRejected) {
  JointCommandData command;
  command.plan_id = 5;
  for (int i = 0; i < kNumJoints; ++i) {
    command.q_des[i] = 0.1 * i;
    command.qd_des[i] = -0.1 * i;
    command.kp[i] = 20.0 + i;
    command.kd[i] = 0.5;
    command.tau_ff[i] = 0.01 * i * i;
  }
  command.leg_mode = {LegMode::Enabled, LegMode::LowTorque, LegMode::Disabled, LegMode::Enabled};
  mato_msg_JointCommand msg = to_msg(command);
  EXPECT_EQ(msg.leg_mode[1], mato_msg_LEG_LOW_TORQUE);
  EXPECT_EQ(msg.kp[11], 31.0);
  const JointCommandData back = from_msg(msg);
  EXPECT_EQ(back.plan_id, 5u);
  EXPECT_EQ(back.q_des, command.q_des);
  EXPECT_EQ(back.qd_des, command.qd_des);
  EXPECT_EQ(back.kp, command.kp);
  EXPECT_EQ(back.kd, command.kd);
  EXPECT_EQ(back.tau_ff, command.tau_ff);
  EXPECT_EQ(back.leg_mode, command.leg_mode);

  msg.kp[6] = -1.0;
  EXPECT_THROW(from_msg(msg), Error);
}

class ShippedMotion : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedMotion, RoundTripsThroughAPlanRequest) {
  const std::string path = std::string(MATO_DEPLOY_DIR) + "/motions/" + GetParam();
  const motion::MotionSpec spec =
      motion::load_motion_spec(path, std::string(MATO_DEPLOY_DIR) + "/robots");
  const auto msg = to_msg(spec, 77);
  EXPECT_EQ(msg->plan_id, 77u);
  EXPECT_EQ(msg->duration_ns, to_nanoseconds(spec.duration));
  const motion::MotionSpec back = from_msg(msg.get());
  EXPECT_TRUE(back == spec) << GetParam();
  // Spot checks that do not go through from_msg.
  EXPECT_EQ(msg->initial_pose.has_position, spec.initial.position.has_value());
  EXPECT_EQ(msg->terrain.boxes._length, spec.terrain.boxes.size());
  EXPECT_EQ(msg->contacts[3].stance._length, spec.contacts.stance(3).size());
}

std::vector<std::string> shipped_motions() {
  std::vector<std::string> names;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(MATO_DEPLOY_DIR) + "/motions"))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Deploy, ShippedMotion, ::testing::ValuesIn(shipped_motions()),
                         [](const auto& param_info) {
                           return param_info.param.substr(0, param_info.param.size() - 5);
                         });

motion::MotionSpec small_spec() {
  motion::MotionSpec spec;
  spec.name = "hop";
  spec.robot = "mini_cheetah";
  spec.duration = 0.5;
  std::array<std::vector<motion::Interval>, kNumLegs> stance;
  for (auto& leg : stance) leg = {{0.0, 0.2}, {0.3, 0.5}};
  spec.contacts = motion::ContactSchedule(stance, 0.5, 0.01);
  spec.initial.position = Vec3(0, 0, 0.3);
  spec.initial.rpy = Vec3::Zero();
  spec.final.rpy = Vec3(0, 0, M_PI);
  motion::LegVectors feet = motion::LegVectors::Constant(0.1);
  spec.final.feet = feet;
  spec.waypoints.push_back({0.25, motion::Pose{}});
  spec.waypoints.back().pose.position = Vec3(0.1, 0, 0.4);
  spec.terrain.boxes.push_back({{0.5, 1.0, -0.5, 0.5}, 0.1});
  spec.terrain.inclines.push_back({{1.0, 2.0, -0.5, 0.5}, Vec3(1.0, 0, 0.1), 0.2, 0.1});
  spec.terrain.gaps.push_back({{2.0, 2.5, -1.0, 1.0}});
  spec.options.wholebody_tracking[motion::TrackingTerm::FeetStance] = 0.0;  // set, and zero
  spec.options.wholebody_tracking[motion::TrackingTerm::BaseOrientation] = 250.0;
  spec.options.first_iteration_tracking[motion::TrackingTerm::FeetSwing] = 100.0;
  spec.options.force_rate = 0.0;  // set, and zero: off whatever the planner's default
  spec.options.swing_clearance = 0.015;
  return spec;
}

TEST(ConvertPlan, CarriesEveryPartOfTheSpec) {
  const motion::MotionSpec spec = small_spec();
  const auto msg = to_msg(spec, 3);
  EXPECT_FALSE(msg->final_pose.has_position);
  EXPECT_TRUE(msg->final_pose.has_feet);
  EXPECT_EQ(msg->final_pose.rpy[2], M_PI);
  EXPECT_EQ(msg->waypoints._buffer[0].time_ns, 250'000'000);
  EXPECT_EQ(msg->terrain.inclines._buffer[0].origin[2], 0.1);
  EXPECT_EQ(msg->contacts[2].stance._buffer[1].start_ns, 300'000'000);
  EXPECT_EQ(msg->options.time_step_ns, 10'000'000);
  EXPECT_TRUE(msg->options.wholebody_tracking.has_weight[4]);  // feet_stance
  EXPECT_EQ(msg->options.wholebody_tracking.weight[4], 0.0);
  EXPECT_EQ(msg->options.wholebody_tracking.weight[5], 250.0);  // base_orientation
  EXPECT_FALSE(msg->options.wholebody_tracking.has_weight[0]);
  EXPECT_FALSE(msg->options.wholebody_tracking.has_weight[3]);
  EXPECT_TRUE(msg->options.first_iteration_tracking.has_weight[3]);  // feet_swing
  EXPECT_EQ(msg->options.first_iteration_tracking.weight[3], 100.0);
  EXPECT_FALSE(msg->options.first_iteration_tracking.has_weight[5]);
  EXPECT_TRUE(msg->options.has_force_rate);
  EXPECT_EQ(msg->options.swing_clearance, 0.015);
  EXPECT_TRUE(from_msg(msg.get()) == spec);
}

TEST(ConvertPlan, AScheduleOffTheKnotGridIsRejectedWithItsPlace) {
  auto msg = to_msg(small_spec(), 3);
  msg->contacts[1].stance._buffer[0].end_ns = 205'000'000;  // between knots at 10 ms
  try {
    from_msg(msg.get());
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("PlanRequest.contacts: "));
    EXPECT_THAT(e.what(), HasSubstr("FL[0]"));
  }
}

TEST(ConvertPlan, ResidualsKeepTheirMeaning) {
  const mato_msg_Residuals msg = to_msg(motion::ConsensusResiduals{0.1, 0.2, 0.3, 0.4, 0.5});
  EXPECT_EQ(msg.com, 0.1);
  EXPECT_EQ(msg.ee, 0.2);
  EXPECT_EQ(msg.am, 0.3);
  EXPECT_EQ(msg.orientation, 0.4);
  EXPECT_EQ(msg.inertia, 0.5);  // kg m^2
  const motion::ConsensusResiduals back = from_msg(msg);
  EXPECT_EQ(back.am, 0.3);
  EXPECT_EQ(back.inertia, 0.5);
}

}  // namespace
}  // namespace mato::dds
