#pragma once
// The systemd notification protocol (sd_notify(3)) without libsystemd: one datagram per state
// change to the AF_UNIX socket named by $NOTIFY_SOCKET. A service built for Type=notify calls
// ready() once it serves, watchdog() from its main loop (at least twice per WatchdogSec), and
// stopping() when it begins to shut down. Outside systemd ($NOTIFY_SOCKET unset) every call is a
// no-op, so the same binary runs by hand, under tests and under systemd.
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace mato {

class SystemdNotifier {
 public:
  // Reads $NOTIFY_SOCKET and $WATCHDOG_USEC once. Throws mato::Error when the socket path is
  // set but malformed (too long for sockaddr_un), since systemd would then never see READY.
  SystemdNotifier();
  ~SystemdNotifier();
  SystemdNotifier(const SystemdNotifier&) = delete;
  SystemdNotifier& operator=(const SystemdNotifier&) = delete;

  bool enabled() const { return fd_ >= 0; }
  // The watchdog period systemd asked for (WatchdogSec), zero when none.
  std::chrono::nanoseconds watchdog_period() const { return watchdog_period_; }

  void ready(std::string_view status = {});
  void stopping();
  void status(std::string_view text);
  // Sends WATCHDOG=1 at most once per half watchdog period (cheap to call every tick; the
  // datagram itself is only sent when due). Safe from a real-time loop: no allocation.
  void watchdog();

 private:
  void send(std::string_view message);

  int fd_ = -1;
  std::string address_;  // sun_path, with a leading '\0' for abstract sockets
  std::chrono::nanoseconds watchdog_period_{0};
  std::int64_t last_watchdog_ns_ = 0;
};

}  // namespace mato
