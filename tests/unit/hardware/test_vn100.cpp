// VN-100 binary packets: CRC against its published check value, hand-built packets (bytes
// written out literally; their CRCs computed with an independent CRC-16/XMODEM, Python's
// binascii.crc_hqx), a bad CRC, resync after garbage, split feeds, and the frame conversion.
#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "mato/hardware/imu.hpp"
#include "mato/hardware/vn100.hpp"

namespace mato::hardware {
namespace {

// Quaternion (0, 0, 0, 1), rate (0.5, 0, -0.25), acceleration (0, 0, -9.81); CRC 0x63A5.
const std::vector<std::uint8_t> kLevelPacket = {
    0xFA, 0x01, 0x30, 0x01,                                                  // sync, group, fields
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // qx qy qz
    0x00, 0x00, 0x80, 0x3F,                                                  // qw = 1
    0x00, 0x00, 0x00, 0x3F, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0xBE,  // 0.5 0 -0.25
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xC3, 0xF5, 0x1C, 0xC1,  // 0 0 -9.81
    0x63, 0xA5};                                                             // CRC, MSB first

// Quaternion (0, 0, sqrt(1/2), sqrt(1/2)) (90 deg about z), rate (0, 0, 1), acceleration (1, 2, 3).
const std::vector<std::uint8_t> kTurnedPacket = {
    0xFA, 0x01, 0x30, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF3, 0x04, 0x35, 0x3F,
    0xF3, 0x04, 0x35, 0x3F, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3F,
    0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x40, 0x40, 0x25, 0xD1};

// The level packet with TimeStartup (bit 0, uint64 123456789) in front: fields 0x0131.
const std::vector<std::uint8_t> kWithTimePacket = {
    0xFA, 0x01, 0x31, 0x01, 0x15, 0xCD, 0x5B, 0x07, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3F,
    0x00, 0x00, 0x00, 0x3F, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0xBE, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xC3, 0xF5, 0x1C, 0xC1, 0xF9, 0x01};

void expect_level(const Vn100Sample& s) {
  EXPECT_EQ(s.orientation.w(), 1.0);
  EXPECT_EQ(s.orientation.vec(), Vec3::Zero());
  EXPECT_EQ(s.angular_rate, Vec3(0.5, 0.0, -0.25));
  EXPECT_EQ(s.acceleration, Vec3(0.0, 0.0, static_cast<double>(-9.81f)));
}

TEST(Vn100, CrcCheckValue) {
  const std::string check = "123456789";
  EXPECT_EQ(
      crc16_ccitt(std::span(reinterpret_cast<const std::uint8_t*>(check.data()), check.size())),
      0x31C3);
}

TEST(Vn100, ParsesHandBuiltPacket) {
  Vn100Parser parser;
  EXPECT_EQ(parser.feed(kLevelPacket), 1u);
  const auto sample = parser.take();
  ASSERT_TRUE(sample.has_value());
  expect_level(*sample);
  EXPECT_FALSE(parser.take().has_value());
  EXPECT_EQ(parser.counters().packets, 1u);
  EXPECT_EQ(parser.counters().skipped_bytes, 0u);
}

TEST(Vn100, ParsesQuaternionInScalarLastOrder) {
  Vn100Parser parser;
  parser.feed(kTurnedPacket);
  const auto sample = parser.take();
  ASSERT_TRUE(sample.has_value());
  const Vec3 x_in_ned = sample->orientation * Vec3::UnitX();
  EXPECT_NEAR(x_in_ned.x(), 0.0, 1e-6);
  EXPECT_NEAR(x_in_ned.y(), 1.0, 1e-6);
  EXPECT_EQ(sample->acceleration, Vec3(1.0, 2.0, 3.0));
}

TEST(Vn100, SkipsOtherCommonFieldsBySize) {
  Vn100Parser parser;
  EXPECT_EQ(parser.feed(kWithTimePacket), 1u);
  expect_level(*parser.take());
}

TEST(Vn100, BadCrcIsCountedAndDropped) {
  std::vector<std::uint8_t> bad = kLevelPacket;
  bad[20] ^= 0x04;  // a payload bit
  Vn100Parser parser;
  EXPECT_EQ(parser.feed(bad), 0u);
  EXPECT_FALSE(parser.take().has_value());
  EXPECT_EQ(parser.counters().crc_errors, 1u);
  // The next good packet still gets through.
  EXPECT_EQ(parser.feed(kLevelPacket), 1u);
  EXPECT_EQ(parser.counters().packets, 1u);
}

TEST(Vn100, ResyncsAfterGarbageIncludingFalseSyncBytes) {
  std::vector<std::uint8_t> stream = {0x12, 0xFA, 0x01, 0x30, 0x01, 0x55, 0xFA, 0xFA, 0x00, 0x99};
  stream.insert(stream.end(), kLevelPacket.begin(), kLevelPacket.end());
  stream.insert(stream.end(), {0xFA, 0x07});  // a sync followed by a group we cannot size
  stream.insert(stream.end(), kTurnedPacket.begin(), kTurnedPacket.end());
  Vn100Parser parser;
  EXPECT_EQ(parser.feed(stream), 2u);
  EXPECT_EQ(parser.counters().packets, 2u);
  // Only the newest survives a take.
  const auto sample = parser.take();
  ASSERT_TRUE(sample.has_value());
  EXPECT_EQ(sample->acceleration, Vec3(1.0, 2.0, 3.0));
  EXPECT_GE(parser.counters().skipped_bytes, 12u);
}

TEST(Vn100, PacketsSplitAcrossFeedsOneByteAtATime) {
  Vn100Parser parser;
  std::size_t completed = 0;
  for (std::uint8_t byte : kLevelPacket) completed += parser.feed(std::span(&byte, 1));
  EXPECT_EQ(completed, 1u);
  expect_level(*parser.take());
}

TEST(Vn100, EncoderProducesTheHandBuiltBytes) {
  Vn100Sample s;
  s.angular_rate = Vec3(0.5, 0.0, -0.25);
  s.acceleration = Vec3(0.0, 0.0, -9.81);
  const auto packet = encode_vn100(s);
  EXPECT_EQ(std::vector<std::uint8_t>(packet.begin(), packet.end()), kLevelPacket);
}

TEST(Vn100, AsciiCommandsCarryTheXorChecksum) {
  // XOR of "VNWRG,06,0" is 0x6C; of "VNWRG,75,1,2,01,0130" is 0x74 (worked out character by
  // character).
  EXPECT_EQ(vn100_command("VNWRG,06,0"), "$VNWRG,06,0*6C\r\n");
  const auto commands = vn100_setup_commands({.async_port = 1, .rate_divisor = 2});
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_EQ(commands[1], "$VNWRG,75,1,2,01,0130*74\r\n");
  EXPECT_EQ(vn100_baud_command({.baud = 921600}), vn100_command("VNWRG,05,921600"));
}

TEST(ImuFrames, LevelSensorMountedUpsideDownReadsGravityUpInTheBase) {
  // Default mounting: sensor x forward, y right, z down. A level robot: the sensor's NED
  // attitude is identity, its accelerometer reads -9.81 on z.
  Vn100Sample s;
  s.acceleration = Vec3(0.0, 0.0, -9.81);
  s.angular_rate = Vec3(0.1, 0.2, 0.3);
  const ImuSample base = to_base(s, ImuMounting{});
  EXPECT_TRUE(base.orientation.toRotationMatrix().isIdentity(1e-12));
  EXPECT_TRUE(base.linear_acceleration.isApprox(Vec3(0.0, 0.0, 9.81)));
  EXPECT_TRUE(base.angular_velocity.isApprox(Vec3(0.1, -0.2, -0.3)));
}

TEST(ImuFrames, NoseDownPitchIsPositivePitchInMato) {
  // Sensor pitched nose down by 0.3 rad in NED (rotation about its y = right axis by -0.3):
  // in mato's z-up frame a nose-down pitch is a positive rotation about base y (left).
  Vn100Sample s;
  s.orientation = Quat(Eigen::AngleAxisd(-0.3, Vec3::UnitY()));
  const ImuSample base = to_base(s, ImuMounting{});
  const Vec3 nose = base.orientation * Vec3::UnitX();
  EXPECT_NEAR(nose.z(), -std::sin(0.3), 1e-12);  // nose points down
  const Quat expected(Eigen::AngleAxisd(0.3, Vec3::UnitY()));
  EXPECT_NEAR(base.orientation.angularDistance(expected), 0.0, 1e-12);
}

TEST(ImuFrames, ToSensorInvertsToBase) {
  ImuMounting mounting;
  mounting.base_from_sensor = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  ImuSample base;
  base.orientation = Quat(Eigen::AngleAxisd(1.1, Vec3(-1, 0.5, 2).normalized()));
  base.angular_velocity = Vec3(0.3, -0.2, 1.5);
  base.linear_acceleration = Vec3(0.5, 1.0, 9.0);
  const ImuSample back = to_base(to_sensor(base, mounting), mounting);
  EXPECT_NEAR(back.orientation.angularDistance(base.orientation), 0.0, 1e-12);
  EXPECT_TRUE(back.angular_velocity.isApprox(base.angular_velocity, 1e-12));
  EXPECT_TRUE(back.linear_acceleration.isApprox(base.linear_acceleration, 1e-12));
}

TEST(Vn100Reader, ReadsPacketsFromAPseudoTerminal) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  const std::string slave = ptsname(master);
  Vn100Reader reader(SerialPort(slave, 921600), ImuMounting{});
  EXPECT_FALSE(reader.poll().has_value());
  ASSERT_EQ(::write(master, kLevelPacket.data(), kLevelPacket.size()),
            static_cast<ssize_t>(kLevelPacket.size()));
  std::optional<ImuSample> sample;
  for (int i = 0; i < 200 && !sample; ++i) {  // the pty delivers asynchronously
    sample = reader.poll();
    if (!sample) usleep(1000);
  }
  ASSERT_TRUE(sample.has_value());
  EXPECT_TRUE(sample->linear_acceleration.isApprox(Vec3(0.0, 0.0, 9.81), 1e-6));
  EXPECT_EQ(reader.counters().packets, 1u);
  ::close(master);
}

}  // namespace
}  // namespace mato::hardware
