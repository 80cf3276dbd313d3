#pragma once
// A serial line in raw mode (8N1, no flow control, no line discipline), read without blocking:
// the VN-100's port on the robot, or a pseudo-terminal of the emulated IMU.
#include <cstdint>
#include <span>
#include <string>

#include "mato/hardware/file_descriptor.hpp"

namespace mato::hardware {

class SerialPort {
 public:
  // Opens `path` non-blocking and sets raw 8N1 at `baud` (one of the standard rates up to
  // 4000000). Throws mato::Error naming the path and the failing step.
  SerialPort(std::string path, int baud);

  // Whatever bytes are waiting, up to buffer.size(); 0 if none. Returns -1 on a read error
  // (last_error() says which).
  long read_some(std::span<std::uint8_t> buffer);
  // Writes everything (waiting for the line as needed, at most `timeout_ms`); false on error.
  bool write_all(std::span<const std::uint8_t> bytes, int timeout_ms = 200);
  bool write_all(const std::string& text, int timeout_ms = 200);
  // Changes the line rate (e.g. after telling the device to switch).
  void set_baud(int baud);

  int fd() const { return fd_.get(); }
  const std::string& path() const { return path_; }
  const std::string& last_error() const { return error_; }

 private:
  std::string path_;
  FileDescriptor fd_;
  std::string error_;
};

}  // namespace mato::hardware
