#include "mato/core/systemd_notify.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <cstring>

#include "mato/core/clock.hpp"
#include "mato/core/error.hpp"

namespace mato {
namespace {

std::chrono::nanoseconds watchdog_from_environment() {
  const char* usec = std::getenv("WATCHDOG_USEC");
  if (usec == nullptr) return std::chrono::nanoseconds{0};
  // WATCHDOG_PID, when set, names the process the watchdog is for; a child must not answer.
  if (const char* pid = std::getenv("WATCHDOG_PID");
      pid != nullptr && std::atol(pid) != ::getpid()) {
    return std::chrono::nanoseconds{0};
  }
  char* end = nullptr;
  const unsigned long long value = std::strtoull(usec, &end, 10);
  if (end == usec || *end != '\0') fail("WATCHDOG_USEC is not a number: '{}'", usec);
  return std::chrono::microseconds{value};
}

}  // namespace

SystemdNotifier::SystemdNotifier() {
  const char* socket_path = std::getenv("NOTIFY_SOCKET");
  if (socket_path == nullptr || socket_path[0] == '\0') return;
  address_ = socket_path;
  if (address_[0] == '@') address_[0] = '\0';  // abstract namespace
  sockaddr_un probe{};
  ensure(address_.size() < sizeof(probe.sun_path),
         "NOTIFY_SOCKET is longer than a unix socket path ({} bytes): '{}'", address_.size(),
         socket_path);
  watchdog_period_ = watchdog_from_environment();
  fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ensure(fd_ >= 0, "cannot open a socket for NOTIFY_SOCKET: {}", std::strerror(errno));
}

SystemdNotifier::~SystemdNotifier() {
  if (fd_ >= 0) ::close(fd_);
}

void SystemdNotifier::ready(std::string_view text) {
  if (!enabled()) return;
  std::string message = "READY=1";
  if (!text.empty()) message.append("\nSTATUS=").append(text);
  send(message);
  last_watchdog_ns_ = monotonic_ns();
}

void SystemdNotifier::stopping() { send("STOPPING=1"); }

void SystemdNotifier::status(std::string_view text) {
  if (!enabled()) return;
  send(std::string("STATUS=").append(text));
}

void SystemdNotifier::watchdog() {
  if (!enabled() || watchdog_period_.count() == 0) return;
  const std::int64_t now = monotonic_ns();
  if (now - last_watchdog_ns_ < watchdog_period_.count() / 2) return;
  last_watchdog_ns_ = now;
  send("WATCHDOG=1");
}

void SystemdNotifier::send(std::string_view message) {
  if (!enabled()) return;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, address_.data(), address_.size());
  const auto length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + address_.size());
  // Best effort, as sd_notify: a missing manager must never stop the service.
  (void)::sendto(fd_, message.data(), message.size(), MSG_NOSIGNAL | MSG_DONTWAIT,
                 reinterpret_cast<const sockaddr*>(&address), length);
}

}  // namespace mato
