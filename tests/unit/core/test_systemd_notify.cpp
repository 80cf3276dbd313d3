// SystemdNotifier against a real AF_UNIX datagram socket standing in for systemd's.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "mato/core/error.hpp"
#include "mato/core/systemd_notify.hpp"

namespace {

// A bound datagram socket at a fresh path, as the service manager holds one.
class FakeManager {
 public:
  FakeManager() {
    path_ = "/tmp/mato-notify-" + std::to_string(::getpid()) + ".sock";
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    path_.copy(address.sun_path, path_.size());
    EXPECT_EQ(::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)), 0);
  }
  ~FakeManager() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }
  // The next datagram, or "" when none arrives within 200 ms.
  std::string receive() {
    timeval timeout{0, 200000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
    char buffer[512];
    const auto n = ::recv(fd_, buffer, sizeof(buffer), 0);
    return n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string();
  }

 private:
  std::string path_;
  int fd_ = -1;
};

class SystemdNotifyTest : public ::testing::Test {
 protected:
  void TearDown() override {
    ::unsetenv("NOTIFY_SOCKET");
    ::unsetenv("WATCHDOG_USEC");
    ::unsetenv("WATCHDOG_PID");
  }
};

TEST_F(SystemdNotifyTest, OutsideSystemdEverythingIsANoOp) {
  ::unsetenv("NOTIFY_SOCKET");
  mato::SystemdNotifier notifier;
  EXPECT_FALSE(notifier.enabled());
  notifier.ready("serving");
  notifier.watchdog();
  notifier.stopping();
}

TEST_F(SystemdNotifyTest, SendsReadyStatusAndStopping) {
  FakeManager manager;
  ::setenv("NOTIFY_SOCKET", manager.path().c_str(), 1);
  mato::SystemdNotifier notifier;
  ASSERT_TRUE(notifier.enabled());
  EXPECT_EQ(notifier.watchdog_period().count(), 0);
  notifier.ready("serving plans");
  EXPECT_EQ(manager.receive(), "READY=1\nSTATUS=serving plans");
  notifier.status("2 queued");
  EXPECT_EQ(manager.receive(), "STATUS=2 queued");
  notifier.watchdog();  // no WatchdogSec: nothing is sent
  notifier.stopping();
  EXPECT_EQ(manager.receive(), "STOPPING=1");
}

TEST_F(SystemdNotifyTest, WatchdogIsRateLimitedToHalfThePeriod) {
  FakeManager manager;
  ::setenv("NOTIFY_SOCKET", manager.path().c_str(), 1);
  ::setenv("WATCHDOG_USEC", "100000", 1);  // 100 ms
  mato::SystemdNotifier notifier;
  EXPECT_EQ(notifier.watchdog_period(), std::chrono::milliseconds(100));
  notifier.ready();
  EXPECT_EQ(manager.receive(), "READY=1");
  notifier.watchdog();  // just after READY: not due yet
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  notifier.watchdog();
  notifier.watchdog();  // the second call in the same half period sends nothing
  EXPECT_EQ(manager.receive(), "WATCHDOG=1");
  EXPECT_EQ(manager.receive(), "");
}

TEST_F(SystemdNotifyTest, WatchdogForAnotherProcessIsIgnored) {
  FakeManager manager;
  ::setenv("NOTIFY_SOCKET", manager.path().c_str(), 1);
  ::setenv("WATCHDOG_USEC", "100000", 1);
  ::setenv("WATCHDOG_PID", std::to_string(::getpid() + 1).c_str(), 1);
  mato::SystemdNotifier notifier;
  EXPECT_EQ(notifier.watchdog_period().count(), 0);
}

TEST_F(SystemdNotifyTest, MalformedEnvironmentIsNamed) {
  FakeManager manager;
  ::setenv("NOTIFY_SOCKET", manager.path().c_str(), 1);
  ::setenv("WATCHDOG_USEC", "soon", 1);
  try {
    mato::SystemdNotifier notifier;
    FAIL() << "expected an error";
  } catch (const mato::Error& e) {
    EXPECT_NE(std::string(e.what()).find("WATCHDOG_USEC"), std::string::npos) << e.what();
  }
  ::setenv("NOTIFY_SOCKET", std::string(200, 'x').c_str(), 1);
  EXPECT_THROW(mato::SystemdNotifier{}, mato::Error);
}

}  // namespace
