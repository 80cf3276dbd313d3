#include "mato/sim/state_log.hpp"

#include <iterator>

#include <spdlog/fmt/fmt.h>

#include "mato/core/error.hpp"

namespace mato::sim {

namespace {

constexpr std::array<const char*, kNumLegs> kLegs = {"FR", "FL", "HR", "HL"};

std::vector<std::string> joint_names_in_v_order(const model::Model& model) {
  std::vector<std::string> names(static_cast<std::size_t>(model.num_joints()));
  for (int i = 1; i < model.nbodies; ++i)
    names[static_cast<std::size_t>(model.idx_v[i] - 6)] = model.joint_names[i];
  return names;
}

void append(std::string& line, double x) {
  fmt::format_to(std::back_inserter(line), ",{:.17g}", x);
}

}  // namespace

std::vector<std::string> log_columns(const model::Model& model) {
  std::vector<std::string> c{"time",   "step",    "mode",    "base_x",  "base_y",
                             "base_z", "base_qx", "base_qy", "base_qz", "base_qw"};
  const std::vector<std::string> joints = joint_names_in_v_order(model);
  for (const auto& j : joints) c.push_back("q_" + j);
  for (const char* s : {"base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz"})
    c.emplace_back(s);
  for (const auto& j : joints) c.push_back("qd_" + j);
  for (const auto& j : joints) c.push_back("tau_" + j);
  for (const char* leg : kLegs) c.push_back(std::string("contact_") + leg);
  for (const char* leg : kLegs)
    for (const char* axis : {"x", "y", "z"}) c.push_back(std::string("force_") + leg + "_" + axis);
  c.emplace_back("body_contact");
  for (const char* s : {"imu_qx", "imu_qy", "imu_qz", "imu_qw", "imu_wx", "imu_wy", "imu_wz",
                        "imu_ax", "imu_ay", "imu_az"})
    c.emplace_back(s);
  for (const char* field : {"cmd_q_", "cmd_qd_", "cmd_kp_", "cmd_kd_", "cmd_ff_"})
    for (const auto& j : joints) c.push_back(field + j);
  return c;
}

StateLog::StateLog(const std::string& path, const model::Model& model) : path_(path), out_(path) {
  ensure(out_.good(), "sim log: cannot write '{}'", path);
  const std::vector<std::string> columns = log_columns(model);
  std::string header;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (k > 0) header += ',';
    header += columns[k];
  }
  out_ << header << '\n';
}

void StateLog::write(const SimState& s, const JointCommand& command) {
  line_.clear();
  // Doubles at 17 significant digits: the log reproduces the state bit for bit.
  fmt::format_to(std::back_inserter(line_), "{:.17g},{},{}", s.time, s.step,
                 static_cast<int>(s.motor_mode));
  for (Eigen::Index k = 0; k < s.q.size(); ++k) append(line_, s.q[k]);
  for (Eigen::Index k = 0; k < s.v.size(); ++k) append(line_, s.v[k]);
  for (Eigen::Index k = 0; k < s.tau.size(); ++k) append(line_, s.tau[k]);
  for (bool c : s.foot_contact) line_ += c ? ",1" : ",0";
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int a = 0; a < 3; ++a) append(line_, s.foot_force(a, leg));
  line_ += s.body_contact ? ",1" : ",0";
  for (int k = 0; k < 4; ++k) append(line_, s.imu.orientation.coeffs()[k]);
  for (int k = 0; k < 3; ++k) append(line_, s.imu.angular_velocity[k]);
  for (int k = 0; k < 3; ++k) append(line_, s.imu.linear_acceleration[k]);
  for (const VecX* field :
       {&command.q_des, &command.qd_des, &command.kp, &command.kd, &command.tau_ff})
    for (Eigen::Index k = 0; k < field->size(); ++k) append(line_, (*field)[k]);
  line_ += '\n';
  out_ << line_;
  ensure(out_.good(), "sim log: writing '{}' failed (disk full?)", path_);
  ++rows_;
}

void StateLog::flush() { out_.flush(); }

}  // namespace mato::sim
