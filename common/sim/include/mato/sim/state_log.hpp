#pragma once
// The simulator's full-rate log: one CSV row per physics step, a header row naming every column
// (docs/sim.md lists them). Plain text so that any report tool can plot it.
//
// Columns: time, step, mode (0 command, 1 damping, 2 off), q (base_x base_y base_z base_qx base_qy
// base_qz base_qw, then q_<joint>), v (base_vx base_vy base_vz base_wx base_wy base_wz, then
// qd_<joint>), tau_<joint>, contact_<leg>, force_<leg>_{x,y,z}, body_contact,
// imu_{qx,qy,qz,qw,wx,wy,wz,ax,ay,az}, and the command in force: cmd_q_, cmd_qd_, cmd_kp_,
// cmd_kd_, cmd_ff_<joint>. Joint names are the URDF's, legs FR FL HR HL.
#include <fstream>
#include <string>
#include <vector>

#include "mato/model/model.hpp"
#include "mato/sim/motor.hpp"
#include "mato/sim/sim_state.hpp"

namespace mato::sim {

// Column names for `model` (joint names in q/v order).
std::vector<std::string> log_columns(const model::Model& model);

class StateLog {
 public:
  // Creates (truncates) the file and writes the header; throws mato::Error if it cannot.
  StateLog(const std::string& path, const model::Model& model);
  void write(const SimState& state, const JointCommand& command);
  void flush();
  const std::string& path() const { return path_; }
  std::uint64_t rows() const { return rows_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::string line_;  // reused row buffer
  std::uint64_t rows_ = 0;
};

}  // namespace mato::sim
