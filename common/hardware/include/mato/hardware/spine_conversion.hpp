#pragma once
// Between mato's joints and the spine boards' units, per leg, from the robot YAML's `spine`
// table (robots.md). Every joint is an affine map spine = ratio * model + offset, with
//   abad, hip: ratio = sign (+-1);   knee: ratio = 1 / knee_sign (the knee's extra reduction),
// so that, for every joint,
//   spine_q = ratio q + offset,  spine_qd = ratio qd,  spine_tau = tau / ratio,
//   spine_kp = kp / ratio^2,     spine_kd = kd / ratio^2,
// and back q = (spine_q - offset) / ratio, qd = spine_qd / ratio. For the knee this is the
// table's "q / sign + offset", "qd / sign", "tau * sign" and "(spine_q - offset) * sign".
// The gains follow from the spine's own PD law in its units: with the conversion above the
// joint-side torque is exactly kp (q_des - q) + kd (qd_des - qd) + tau_ff (robots.md gives no
// gain conversion; abad and hip gains pass unchanged, knee gains are scaled by 0.6429^2).
#include <array>

#include "mato/hardware/joint_types.hpp"
#include "mato/hardware/spine_frame.hpp"
#include "mato/model/robot_config.hpp"

namespace mato::hardware {

struct JointMap {
  double ratio = 1.0;   // spine units per model unit
  double offset = 0.0;  // rad, spine position at model zero
};

// Board b drives legs 2b and 2b + 1 (board 0: FR, FL on /dev/spidev2.0; board 1: HR, HL).
constexpr int leg_of(int board, int slot) { return kLegsPerBoard * board + slot; }

// Spine-side joint state of one board (positions and rates), [kind][slot].
struct BoardJointState {
  std::array<std::array<double, kLegsPerBoard>, 3> q{}, qd{};
};

class SpineConversion {
 public:
  // Throws mato::Error naming the entry if a sign is zero or not finite.
  explicit SpineConversion(const model::SpineConfig& config);

  const JointMap& map(int leg, int kind) const {
    return maps_.at(static_cast<std::size_t>(joint_index(leg, kind)));
  }

  // The frame board `board` receives for `command` (float32 rounding happens here).
  BoardCommand to_board(const JointCommand& command, int board) const;
  // The reply's legs into `out` (only the legs of `board` are written).
  void from_board(const BoardReply& reply, int board, JointMeasurement& out) const;

  // Joint state either way (the emulated spine reads the simulator in model units).
  BoardJointState to_spine_state(const JointVector& q, const JointVector& qd, int board) const;
  // Spine torques of one board ([kind][slot]) to model torques in `tau` (only that board's legs).
  void torques_from_spine(const std::array<std::array<double, kLegsPerBoard>, 3>& spine_tau,
                          int board, JointVector& tau) const;

 private:
  std::array<JointMap, kNumJoints> maps_{};
};

}  // namespace mato::hardware
