#include "mato/hardware/vn100.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <utility>

#include <spdlog/fmt/fmt.h>

namespace mato::hardware {
namespace {

// Payload bytes of the common-group fields, by bit (VN-100 manual, common group). Bit 15 is
// reserved: 0 marks it unsizeable.
constexpr std::array<std::size_t, 16> kCommonFieldBytes = {
    8,   // 0 TimeStartup (uint64)
    8,   // 1 TimeGps
    8,   // 2 TimeSyncIn
    12,  // 3 YawPitchRoll (3 float)
    16,  // 4 Quaternion (4 float)
    12,  // 5 AngularRate (3 float)
    24,  // 6 Position (3 double)
    12,  // 7 Velocity (3 float)
    12,  // 8 Accel (3 float)
    24,  // 9 Imu (6 float)
    20,  // 10 MagPres (5 float)
    28,  // 11 DeltaTheta (7 float)
    2,   // 12 InsStatus (uint16)
    4,   // 13 SyncInCnt (uint32)
    8,   // 14 TimeGpsPps (uint64)
    0,   // 15 reserved
};

float read_float(const std::uint8_t* p) {
  std::uint32_t bits = std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) |
                       (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[3]} << 24);
  return std::bit_cast<float>(bits);
}

void write_float(std::uint8_t* p, double value) {
  const auto bits = std::bit_cast<std::uint32_t>(static_cast<float>(value));
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(bits >> (8 * i));
}

}  // namespace

std::uint16_t crc16_ccitt(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0;
  for (std::uint8_t byte : bytes) {
    crc = static_cast<std::uint16_t>(crc ^ (std::uint16_t{byte} << 8));
    for (int bit = 0; bit < 8; ++bit)
      crc = (crc & 0x8000u) != 0 ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021u)
                                 : static_cast<std::uint16_t>(crc << 1);
  }
  return crc;
}

std::size_t Vn100Parser::feed(std::span<const std::uint8_t> bytes) {
  completed_ = 0;
  while (!bytes.empty()) {
    const std::size_t n = std::min(bytes.size(), kCapacity - size_);
    std::memcpy(buffer_.data() + size_, bytes.data(), n);
    size_ += n;
    bytes = bytes.subspan(n);
    parse_buffer();
    if (size_ == kCapacity) drop(1);  // cannot happen with sizeable packets; never stall
  }
  return completed_;
}

std::optional<Vn100Sample> Vn100Parser::take() { return std::exchange(latest_, std::nullopt); }

void Vn100Parser::drop(std::size_t count) {
  std::memmove(buffer_.data(), buffer_.data() + count, size_ - count);
  size_ -= count;
}

void Vn100Parser::parse_buffer() {
  while (size_ > 0) {
    if (buffer_[0] != kVn100Sync) {
      const auto* sync = std::find(
          buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(size_), kVn100Sync);
      const auto skip = static_cast<std::size_t>(sync - buffer_.begin());
      counters_.skipped_bytes += skip;
      drop(skip);
      continue;
    }
    if (size_ < 4) return;  // sync, group, field mask
    const std::uint8_t group = buffer_[1];
    const std::uint16_t fields = static_cast<std::uint16_t>(buffer_[2] | (buffer_[3] << 8));
    if (group != kVn100CommonGroup || (fields & 0x8000u) != 0) {
      ++counters_.unsupported;
      ++counters_.skipped_bytes;
      drop(1);
      continue;
    }
    std::size_t payload = 0;
    for (std::size_t bit = 0; bit < 15; ++bit)
      if ((fields >> bit) & 1u) payload += kCommonFieldBytes[bit];
    const std::size_t total = 4 + payload + 2;
    if (size_ < total) return;
    if (crc16_ccitt(std::span(buffer_.data() + 1, total - 1)) != 0) {
      ++counters_.crc_errors;
      ++counters_.skipped_bytes;
      drop(1);  // the sync byte may have been data: look again from the next byte
      continue;
    }
    if ((fields & kVn100Fields) != kVn100Fields) {
      ++counters_.missing_fields;
      drop(total);
      continue;
    }
    Vn100Sample sample;
    const std::uint8_t* p = buffer_.data() + 4;
    for (std::size_t bit = 0; bit < 15; ++bit) {
      if (((fields >> bit) & 1u) == 0) continue;
      const std::uint16_t field = static_cast<std::uint16_t>(1u << bit);
      if (field == kVn100Quaternion) {
        sample.orientation =
            Quat(read_float(p + 12), read_float(p), read_float(p + 4), read_float(p + 8));
      } else if (field == kVn100AngularRate) {
        sample.angular_rate = Vec3(read_float(p), read_float(p + 4), read_float(p + 8));
      } else if (field == kVn100Accel) {
        sample.acceleration = Vec3(read_float(p), read_float(p + 4), read_float(p + 8));
      }
      p += kCommonFieldBytes[bit];
    }
    drop(total);
    const double norm = sample.orientation.norm();
    if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-3 || !sample.angular_rate.allFinite() ||
        !sample.acceleration.allFinite()) {
      ++counters_.missing_fields;  // a good CRC around unusable numbers: not a sample
      continue;
    }
    sample.orientation.normalize();
    latest_ = sample;
    ++counters_.packets;
    ++completed_;
  }
}

std::array<std::uint8_t, kVn100PacketBytes> encode_vn100(const Vn100Sample& sample) {
  std::array<std::uint8_t, kVn100PacketBytes> packet{};
  packet[0] = kVn100Sync;
  packet[1] = kVn100CommonGroup;
  packet[2] = static_cast<std::uint8_t>(kVn100Fields & 0xFF);
  packet[3] = static_cast<std::uint8_t>(kVn100Fields >> 8);
  std::size_t at = 4;
  auto put = [&](double value) {
    write_float(packet.data() + at, value);
    at += 4;
  };
  const Quat& q = sample.orientation;
  for (double v : {q.x(), q.y(), q.z(), q.w()}) put(v);
  for (int i = 0; i < 3; ++i) put(sample.angular_rate[i]);
  for (int i = 0; i < 3; ++i) put(sample.acceleration[i]);
  const std::uint16_t crc = crc16_ccitt(std::span(packet.data() + 1, kVn100PacketBytes - 3));
  packet[kVn100PacketBytes - 2] = static_cast<std::uint8_t>(crc >> 8);
  packet[kVn100PacketBytes - 1] = static_cast<std::uint8_t>(crc & 0xFF);
  return packet;
}

std::string vn100_command(std::string_view body) {
  std::uint8_t checksum = 0;
  for (char c : body) checksum ^= static_cast<std::uint8_t>(c);
  return fmt::format("${}*{:02X}\r\n", body, checksum);
}

}  // namespace mato::hardware
