#pragma once
// VectorNav VN-100 binary output (VN-100 user manual, "Binary output"): a packet is
//   0xFA | group byte | one 16-bit field mask per active group (little-endian) | payload | CRC
// with the payload fields in bit order, little-endian, and the CRC-16 (CCITT polynomial
// 0x1021, initial value 0, no reflection: CRC-16/XMODEM) over everything after the sync byte,
// appended most significant byte first, so that the CRC over group byte .. CRC is zero.
//
// The gateway asks for the common group (group byte 0x01) with the fields
// Quaternion (bit 4, 4 float32, x y z w), AngularRate (bit 5, 3 float32, rad/s) and Accel
// (bit 8, 3 float32, m/s^2): field mask 0x0130, a 46-byte packet. The parser accepts any
// common-group packet holding those three fields (others are skipped by size) and resyncs on
// garbage and bad CRCs by dropping one byte and looking for the next sync byte.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "mato/core/types.hpp"

namespace mato::hardware {

inline constexpr std::uint8_t kVn100Sync = 0xFA;
inline constexpr std::uint8_t kVn100CommonGroup = 0x01;
inline constexpr std::uint16_t kVn100Quaternion = 1u << 4;
inline constexpr std::uint16_t kVn100AngularRate = 1u << 5;
inline constexpr std::uint16_t kVn100Accel = 1u << 8;
inline constexpr std::uint16_t kVn100Fields =
    kVn100Quaternion | kVn100AngularRate | kVn100Accel;                         // 0x0130
inline constexpr std::size_t kVn100PacketBytes = 1 + 1 + 2 + 16 + 12 + 12 + 2;  // 46

// CRC-16/XMODEM of `bytes` (check value: "123456789" -> 0x31C3).
std::uint16_t crc16_ccitt(std::span<const std::uint8_t> bytes);

// One measurement in the sensor's own axes, as the VN-100 reports it.
struct Vn100Sample {
  Quat orientation = Quat::Identity();  // sensor frame to the local NED frame
  Vec3 angular_rate = Vec3::Zero();     // sensor frame, rad/s
  Vec3 acceleration = Vec3::Zero();  // sensor frame, m/s^2, specific force (-9.81 on z when level)
};

struct Vn100Counters {
  std::uint64_t packets = 0;  // good packets with the three fields
  std::uint64_t crc_errors = 0;
  std::uint64_t skipped_bytes = 0;   // bytes dropped while looking for a packet
  std::uint64_t unsupported = 0;     // a sync byte followed by a group or field we cannot size
  std::uint64_t missing_fields = 0;  // good packets without quaternion, rate and acceleration
};

class Vn100Parser {
 public:
  // Consumes a chunk of the byte stream (any split across packets is fine). Returns the number
  // of good samples it completed.
  std::size_t feed(std::span<const std::uint8_t> bytes);
  // The newest sample completed since the last take (older ones are superseded).
  std::optional<Vn100Sample> take();
  const Vn100Counters& counters() const { return counters_; }

 private:
  void parse_buffer();
  void drop(std::size_t count);

  static constexpr std::size_t kCapacity = 512;  // more than the largest common-group packet
  std::array<std::uint8_t, kCapacity> buffer_{};
  std::size_t size_ = 0;
  std::optional<Vn100Sample> latest_;
  std::size_t completed_ = 0;
  Vn100Counters counters_;
};

// The 46-byte packet for `sample` (what the emulated IMU sends).
std::array<std::uint8_t, kVn100PacketBytes> encode_vn100(const Vn100Sample& sample);

// An ASCII command with its 8-bit XOR checksum: "$" + body + "*" + 2 hex digits + "\r\n",
// the checksum over the characters between '$' and '*'.
std::string vn100_command(std::string_view body);

}  // namespace mato::hardware
