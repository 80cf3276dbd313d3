#include "mato/hardware/imu.hpp"

#include <array>

#include <spdlog/fmt/fmt.h>

#include "mato/core/error.hpp"

namespace mato::hardware {
namespace {

// NED to z-up (x north, y west, z up).
const Mat3& up_from_ned() {
  static const Mat3 c = Vec3(1.0, -1.0, -1.0).asDiagonal();
  return c;
}

}  // namespace

ImuSample to_base(const Vn100Sample& sample, const ImuMounting& mounting) {
  const Mat3& r_bs = mounting.base_from_sensor;
  ImuSample out;
  out.orientation =
      Quat(up_from_ned() * sample.orientation.toRotationMatrix() * r_bs.transpose()).normalized();
  out.angular_velocity = r_bs * sample.angular_rate;
  out.linear_acceleration = r_bs * sample.acceleration;
  return out;
}

Vn100Sample to_sensor(const ImuSample& sample, const ImuMounting& mounting) {
  const Mat3& r_bs = mounting.base_from_sensor;
  Vn100Sample out;
  out.orientation =
      Quat(up_from_ned().transpose() * sample.orientation.toRotationMatrix() * r_bs).normalized();
  out.angular_rate = r_bs.transpose() * sample.angular_velocity;
  out.acceleration = r_bs.transpose() * sample.linear_acceleration;
  return out;
}

std::string vn100_baud_command(const Vn100Setup& setup) {
  return vn100_command(fmt::format("VNWRG,05,{}", setup.baud));
}

std::vector<std::string> vn100_setup_commands(const Vn100Setup& setup) {
  ensure(setup.async_port == 1 || setup.async_port == 2, "vn100: async_port must be 1 or 2, got {}",
         setup.async_port);
  ensure(setup.rate_divisor >= 1 && setup.rate_divisor <= 800,
         "vn100: rate_divisor must be 1..800, got {}", setup.rate_divisor);
  return {
      vn100_command("VNWRG,06,0"),  // async ASCII output off
      vn100_command(fmt::format("VNWRG,75,{},{},{:02X},{:04X}", setup.async_port,
                                setup.rate_divisor, kVn100CommonGroup, kVn100Fields)),
  };
}

Vn100Reader::Vn100Reader(SerialPort port, ImuMounting mounting)
    : port_(std::move(port)), mounting_(std::move(mounting)) {}

bool Vn100Reader::configure(const Vn100Setup& setup) {
  if (setup.baud != setup.initial_baud) {
    if (!port_.write_all(vn100_baud_command(setup))) return false;
    port_.set_baud(setup.baud);  // waits for the command to leave at the old rate first
  }
  for (const std::string& command : vn100_setup_commands(setup))
    if (!port_.write_all(command)) return false;
  return true;
}

std::optional<ImuSample> Vn100Reader::poll() {
  std::array<std::uint8_t, 1024> chunk{};
  for (int reads = 0; reads < 16; ++reads) {  // bounded: a flooding line cannot stall the loop
    const long n = port_.read_some(chunk);
    if (n < 0) {
      ++read_errors_;
      break;
    }
    if (n == 0) break;
    parser_.feed(std::span(chunk.data(), static_cast<std::size_t>(n)));
  }
  const std::optional<Vn100Sample> sample = parser_.take();
  if (!sample) return std::nullopt;
  return to_base(*sample, mounting_);
}

std::string Vn100Reader::describe() const { return "VN-100 on " + port_.path(); }

}  // namespace mato::hardware
