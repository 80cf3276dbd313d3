// Every service speaks systemd's notify protocol (the units are Type=notify with WatchdogSec):
// READY=1 once it serves, WATCHDOG=1 heartbeats from its main loop at the rate WATCHDOG_USEC
// asks for, STOPPING=1 and a clean exit on SIGTERM. The test plays the service manager: it binds
// the datagram socket and hands its path to the real binary in NOTIFY_SOCKET.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <string>
#include <vector>

#include "system_test_env.hpp"

namespace mato::test {
namespace {

class NotifySocket {
 public:
  explicit NotifySocket(const std::string& tag) {
    path_ = "/tmp/mato-notify-" + std::to_string(::getpid()) + "-" + tag + ".sock";
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    path_.copy(address.sun_path, path_.size());
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
      ADD_FAILURE() << "cannot bind " << path_;
    }
  }
  ~NotifySocket() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }
  // Datagrams until one contains `needle` or the timeout passes; true if found.
  bool wait_for(const std::string& needle, Nanoseconds timeout, std::string* seen = nullptr) {
    const Nanoseconds deadline = monotonic_ns() + timeout;
    while (monotonic_ns() < deadline) {
      const Nanoseconds left = deadline - monotonic_ns();
      timeval tv{static_cast<time_t>(left / kSecond),
                 static_cast<suseconds_t>((left % kSecond) / 1000)};
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
      char buffer[1024];
      const auto n = ::recv(fd_, buffer, sizeof(buffer), 0);
      if (n <= 0) continue;
      const std::string message(buffer, static_cast<std::size_t>(n));
      if (seen != nullptr) *seen += message + "|";
      if (message.find(needle) != std::string::npos) return true;
    }
    return false;
  }

 private:
  std::string path_;
  int fd_ = -1;
};

struct Service {
  std::string name;
  std::string executable;
  std::vector<std::string> args;
};

std::string deploy(const std::string& relative) {
  return std::string(MATO_DEPLOY_DIR) + "/" + relative;
}

std::vector<Service> services() {
  const std::string robot = deploy("robots/mini_cheetah.yaml");
  return {
      {"mato-sim",
       MATO_SIM_EXECUTABLE,
       {"--motion", deploy("motions/twisting_jump.yaml"), "--clock", "realtime"}},
      {"mato-gateway", MATO_GATEWAY_EXECUTABLE, {"--spine", "emulated", "--robot", robot}},
      {"mato-mpc", MATO_MPC_EXECUTABLE, {"--robot", robot}},
      {"mato-cen", MATO_CEN_EXECUTABLE, {"--robots", deploy("robots")}},
      {"mato-wbd", MATO_WBD_EXECUTABLE, {"--robots", deploy("robots"), "--threads", "1"}},
  };
}

class ServiceNotifies : public ::testing::TestWithParam<Service> {};

TEST_P(ServiceNotifies, ReadyWatchdogStopping) {
  const Service& service = GetParam();
  NotifySocket manager(service.name);
  ::setenv("NOTIFY_SOCKET", manager.path().c_str(), 1);
  ::setenv("WATCHDOG_USEC", "200000", 1);  // 200 ms: heartbeats due every 100 ms
  ChildProcess child(service.executable, service.args);
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");

  std::string seen;
  ASSERT_TRUE(manager.wait_for("READY=1", 30 * kSecond, &seen))
      << service.name << " never sent READY=1; got: " << seen;
  // Three heartbeats in 1.5 s: the main loop pings at the asked rate (one every 100 ms when
  // healthy; three allows for a loaded CI machine and still fails a service that never pings).
  for (int beat = 0; beat < 3; ++beat) {
    ASSERT_TRUE(manager.wait_for("WATCHDOG=1", 1500'000'000, &seen))
        << service.name << " sent no WATCHDOG=1 (beat " << beat << "); got: " << seen;
  }
  child.send_signal(SIGTERM);
  EXPECT_TRUE(manager.wait_for("STOPPING=1", 10 * kSecond, &seen)) << service.name << ": " << seen;
  const auto status = child.wait_exit(15 * kSecond);
  ASSERT_TRUE(status.has_value()) << service.name << " did not exit on SIGTERM";
  EXPECT_EQ(*status, 0) << service.name;
}

INSTANTIATE_TEST_SUITE_P(Services, ServiceNotifies, ::testing::ValuesIn(services()),
                         [](const ::testing::TestParamInfo<Service>& param) {
                           std::string name = param.param.name;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace mato::test
