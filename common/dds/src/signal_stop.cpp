#include "mato/dds/signal_stop.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>

#include "mato/core/error.hpp"

namespace mato::dds {
namespace {

// The one process-wide fact a signal handler can reach: where to write. -1 when no
// SignalStop exists.
std::atomic<int> g_signal_pipe{-1};

extern "C" void on_signal(int signal_number) {
  const int saved_errno = errno;
  const int fd = g_signal_pipe.load();
  if (fd >= 0) {
    const unsigned char byte = static_cast<unsigned char>(signal_number);
    [[maybe_unused]] const ssize_t written = write(fd, &byte, 1);  // async-signal-safe
  }
  errno = saved_errno;
}

constexpr unsigned char kQuit = 0;  // written by the destructor; no signal has number 0

}  // namespace

SignalStop::SignalStop(const Participant& participant, std::vector<int> signals)
    : guard_(participant), signals_(std::move(signals)) {
  if (pipe2(pipe_, O_CLOEXEC) != 0) fail("SignalStop: pipe2 failed: {}", std::strerror(errno));
  // A full pipe must not block the handler: drop extra bytes instead.
  fcntl(pipe_[1], F_SETFL, fcntl(pipe_[1], F_GETFL) | O_NONBLOCK);
  int expected = -1;
  if (!g_signal_pipe.compare_exchange_strong(expected, pipe_[1])) {
    close(pipe_[0]);
    close(pipe_[1]);
    fail("SignalStop: only one may exist per process at a time");
  }
  watcher_ = std::thread([this] { watch(); });
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  previous_.resize(signals_.size());
  for (std::size_t i = 0; i < signals_.size(); ++i) sigaction(signals_[i], &action, &previous_[i]);
}

SignalStop::~SignalStop() {
  for (std::size_t i = 0; i < signals_.size(); ++i) sigaction(signals_[i], &previous_[i], nullptr);
  g_signal_pipe.store(-1);
  const unsigned char quit = kQuit;
  while (write(pipe_[1], &quit, 1) < 0 && (errno == EINTR || errno == EAGAIN)) usleep(1000);
  watcher_.join();
  close(pipe_[0]);
  close(pipe_[1]);
}

void SignalStop::watch() {
  for (;;) {
    unsigned char byte = 0;
    const ssize_t n = read(pipe_[0], &byte, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || byte == kQuit) return;
    int none = 0;
    signal_.compare_exchange_strong(none, byte);
    dds_set_guardcondition(guard_.handle(), true);
  }
}

}  // namespace mato::dds
