#include "test_data.hpp"

#include <cmath>
#include <cstring>
#include <random>
#include <string>

namespace mato::test {
namespace {

template <std::size_t N> void fill(std::mt19937_64& rng, double (&values)[N]) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (double& v : values) v = u(rng);
}

template <std::size_t N, std::size_t M> void fill(std::mt19937_64& rng, double (&values)[N][M]) {
  for (auto& row : values) fill(rng, row);
}

void unit_quaternion(std::mt19937_64& rng, double (&q)[4]) {
  fill(rng, q);
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= norm;
}

void fill(std::mt19937_64& rng, mato_msg_BaseState& base) {
  fill(rng, base.position);
  unit_quaternion(rng, base.orientation);
  fill(rng, base.linear_velocity);
  fill(rng, base.angular_velocity);
}

void fill(std::mt19937_64& rng, mato_msg_JointState& joints) {
  fill(rng, joints.position);
  fill(rng, joints.velocity);
  fill(rng, joints.effort);
}

}  // namespace

dds::Sample<mato_msg_Trajectory> make_trajectory(std::uint64_t plan_id, std::uint32_t knots) {
  std::mt19937_64 rng(plan_id);
  dds::Sample<mato_msg_Trajectory> sample;
  sample->plan_id = plan_id;
  dds::assign(sample->robot, "mini_cheetah");
  dds::assign(sample->motion, "system_test_" + std::to_string(plan_id));
  dds::resize(sample->joint_names, mato_msg_NUM_JOINTS);
  const char* legs[] = {"FR", "FL", "HR", "HL"};
  const char* joints[] = {"abad", "hip", "knee"};
  for (int j = 0; j < mato_msg_NUM_JOINTS; ++j)
    dds::assign(sample->joint_names._buffer[j], std::string(legs[j / 3]) + "_" + joints[j % 3]);
  dds::resize(sample->knots, knots);
  for (std::uint32_t i = 0; i < knots; ++i) {
    mato_msg_TrajectoryKnot& k = sample->knots._buffer[i];
    k.time_ns = 10'000'000LL * i;
    fill(rng, k.base);
    fill(rng, k.joints);
    fill(rng, k.contact_force);
    fill(rng, k.linear_momentum);
    fill(rng, k.angular_momentum);
    fill(rng, k.com);
    fill(rng, k.foot_position);
    const auto bits = rng();
    for (int leg = 0; leg < mato_msg_NUM_LEGS; ++leg) k.in_contact[leg] = (bits >> leg) & 1u;
  }
  return sample;
}

mato_msg_RobotState make_robot_state(std::uint64_t seq) {
  std::mt19937_64 rng(seq * 0x9E3779B97F4A7C15ULL);
  mato_msg_RobotState msg;
  std::memset(&msg, 0, sizeof msg);
  msg.header.seq = seq;
  msg.base_source = mato_msg_BASE_GROUND_TRUTH;
  fill(rng, msg.base);
  fill(rng, msg.joints);
  unit_quaternion(rng, msg.imu.orientation);
  fill(rng, msg.imu.angular_velocity);
  fill(rng, msg.imu.linear_acceleration);
  const auto bits = rng();
  for (int leg = 0; leg < mato_msg_NUM_LEGS; ++leg) msg.foot_contact[leg] = (bits >> leg) & 1u;
  return msg;
}

}  // namespace mato::test
