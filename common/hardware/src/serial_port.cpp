#include "mato/hardware/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "mato/core/error.hpp"

namespace mato::hardware {
namespace {

speed_t speed_constant(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    case 3000000: return B3000000;
    case 4000000: return B4000000;
    default:
      fail("serial: unsupported baud rate {} (use 9600 .. 921600, 1000000 .. 4000000)", baud);
  }
}

void configure_raw(int fd, int baud, const std::string& path) {
  termios tio{};
  ensure(tcgetattr(fd, &tio) == 0, "serial {}: tcgetattr: {}", path, std::strerror(errno));
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  const speed_t speed = speed_constant(baud);
  ensure(cfsetispeed(&tio, speed) == 0 && cfsetospeed(&tio, speed) == 0, "serial {}: baud {}: {}",
         path, baud, std::strerror(errno));
  ensure(tcsetattr(fd, TCSANOW, &tio) == 0, "serial {}: tcsetattr: {}", path, std::strerror(errno));
}

}  // namespace

SerialPort::SerialPort(std::string path, int baud) : path_(std::move(path)) {
  fd_ = FileDescriptor(::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  ensure(fd_.valid(), "serial: cannot open {}: {}", path_, std::strerror(errno));
  configure_raw(fd_.get(), baud, path_);
  tcflush(fd_.get(), TCIOFLUSH);
}

long SerialPort::read_some(std::span<std::uint8_t> buffer) {
  const ssize_t n = ::read(fd_.get(), buffer.data(), buffer.size());
  if (n >= 0) return static_cast<long>(n);
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
  error_ = path_ + ": read: " + std::strerror(errno);
  return -1;
}

bool SerialPort::write_all(std::span<const std::uint8_t> bytes, int timeout_ms) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_.get(), bytes.data(), bytes.size());
    if (n > 0) {
      bytes = bytes.subspan(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      error_ = path_ + ": write: " + std::strerror(errno);
      return false;
    }
    pollfd p{fd_.get(), POLLOUT, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) {
      error_ = path_ + ": write timed out";
      return false;
    }
  }
  return true;
}

bool SerialPort::write_all(const std::string& text, int timeout_ms) {
  return write_all(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()),
                   timeout_ms);
}

void SerialPort::set_baud(int baud) {
  tcdrain(fd_.get());
  configure_raw(fd_.get(), baud, path_);
}

}  // namespace mato::hardware
