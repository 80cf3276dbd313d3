#pragma once
// The IMU as the rest of the gateway sees it, in mato's frames: orientation base to world
// (z up), angular rate and specific force in the base frame. Behind ImuSource so that the
// estimator and the safety layer do not care whether a VN-100 or the simulator produced it.
//
// Frames: the VN-100 reports its sensor axes against the local NED frame. With R_bs the sensor
// axes in the base frame (the mounting) and C = diag(1, -1, -1) taking NED to a z-up frame
// (x north, y west, z up):
//   R_wb = C R_ns R_bs^T,   omega_b = R_bs omega_s,   f_b = R_bs f_s.
// The world yaw of a z-up frame from NED is arbitrary for mato (x is "forward at start"): the
// estimator removes the initial yaw.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/hardware/serial_port.hpp"
#include "mato/hardware/vn100.hpp"

namespace mato::hardware {

struct ImuSample {
  Quat orientation = Quat::Identity();      // base to world (z up)
  Vec3 angular_velocity = Vec3::Zero();     // base frame, rad/s
  Vec3 linear_acceleration = Vec3::Zero();  // base frame, m/s^2, specific force (+9.81 z level)
};

struct ImuMounting {
  // Sensor axes in the base frame. Default: sensor x forward, y right, z down (the VN-100's
  // own body convention, aligned with the trunk), i.e. diag(1, -1, -1).
  Mat3 base_from_sensor = Vec3(1.0, -1.0, -1.0).asDiagonal();
};

ImuSample to_base(const Vn100Sample& sample, const ImuMounting& mounting);
// The inverse, for the emulated IMU.
Vn100Sample to_sensor(const ImuSample& sample, const ImuMounting& mounting);

class ImuSource {
 public:
  virtual ~ImuSource() = default;
  // The newest sample since the last poll, if any. Never blocks, never throws.
  virtual std::optional<ImuSample> poll() = 0;
  virtual std::string describe() const = 0;
};

// The VN-100's startup configuration (chosen values; the robot's own settings are not
// published): switch the line from the sensor's factory 115200 baud to `baud`, stop ASCII
// output, then binary output 1 on `async_port` with the common group's quaternion, rate and
// acceleration at 800 Hz / rate_divisor.
struct Vn100Setup {
  int initial_baud = 115200;  // the rate the sensor listens at when the gateway starts
  int baud = 921600;          // 400 Hz x 46 bytes x 10 bits = 184 kbit/s needs more than 115200
  int async_port = 1;         // VN-100 serial port 1 or 2 that the gateway is wired to
  int rate_divisor = 2;       // 800 / 2 = 400 Hz
};
// The baud-rate command (register 5), sent at initial_baud.
std::string vn100_baud_command(const Vn100Setup& setup);
// The output commands (register 6, register 75), sent at the new rate.
std::vector<std::string> vn100_setup_commands(const Vn100Setup& setup);

class Vn100Reader final : public ImuSource {
 public:
  Vn100Reader(SerialPort port, ImuMounting mounting);
  // Sends the baud command (if the rates differ), switches the port, then the output commands.
  // False (with the port's error) if the port refused them. The port must be at initial_baud.
  bool configure(const Vn100Setup& setup);
  const std::string& last_error() const { return port_.last_error(); }
  std::optional<ImuSample> poll() override;
  std::string describe() const override;
  const Vn100Counters& counters() const { return parser_.counters(); }
  std::uint64_t read_errors() const { return read_errors_; }

 private:
  SerialPort port_;
  ImuMounting mounting_;
  Vn100Parser parser_;
  std::uint64_t read_errors_ = 0;
};

}  // namespace mato::hardware
