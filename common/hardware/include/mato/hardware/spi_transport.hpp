#pragma once
// Moving one 132-byte full-duplex transfer to a spine board and back. Two implementations:
// Linux spidev (the robot) and a local socket to an emulated board (no hardware).
#include <array>
#include <string>

#include "mato/core/clock.hpp"
#include "mato/hardware/file_descriptor.hpp"
#include "mato/hardware/spine_frame.hpp"

namespace mato::hardware {

class SpiTransport {
 public:
  virtual ~SpiTransport() = default;
  // One transfer with board 0 or 1: sends `tx` while filling `rx`. Returns false on failure,
  // with the reason in last_error(); never throws (it runs inside the real-time loop).
  virtual bool transfer(int board, const SpineBuffer& tx, SpineBuffer& rx) = 0;
  virtual const std::string& last_error() const = 0;
  // "spidev /dev/spidev2.0 /dev/spidev2.1 6000000 Hz", for logs.
  virtual std::string describe() const = 0;
};

struct SpidevOptions {
  std::array<std::string, kSpineBoards> devices{"/dev/spidev2.0", "/dev/spidev2.1"};
  std::uint32_t speed_hz = 6'000'000;
  std::uint8_t mode = 0;  // SPI mode 0: CPOL 0, CPHA 0
  std::uint8_t bits_per_word = 8;
};

// Opens and configures both devices; throws mato::Error naming the device and the failing
// step (open, mode, bits per word, speed).
class SpidevTransport final : public SpiTransport {
 public:
  explicit SpidevTransport(SpidevOptions options = {});
  bool transfer(int board, const SpineBuffer& tx, SpineBuffer& rx) override;
  const std::string& last_error() const override { return error_; }
  std::string describe() const override;

 private:
  SpidevOptions options_;
  std::array<FileDescriptor, kSpineBoards> devices_;
  std::string error_;
};

// Host end of an emulated spine: each board is a SOCK_SEQPACKET socket; a transfer sends the
// 132 command bytes and waits up to `reply_timeout` for the board's 132 bytes. Replies that
// arrive after their transfer gave up are discarded before the next send, so a late reply is
// never taken for the next cycle's.
class SocketSpiTransport final : public SpiTransport {
 public:
  SocketSpiTransport(std::array<FileDescriptor, kSpineBoards> boards, Nanoseconds reply_timeout);
  bool transfer(int board, const SpineBuffer& tx, SpineBuffer& rx) override;
  const std::string& last_error() const override { return error_; }
  std::string describe() const override;

 private:
  std::array<FileDescriptor, kSpineBoards> boards_;
  Nanoseconds reply_timeout_;
  std::string error_;
};

}  // namespace mato::hardware
