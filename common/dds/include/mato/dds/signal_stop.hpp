#pragma once
// Turning SIGINT / SIGTERM into a guard condition, so a service's wait loop ends cleanly
// (writers disposed, participant deleted) instead of dying mid-write.
//
// The signal handler does only what is async-signal-safe: it writes one byte to a pipe. A
// watcher thread reads the pipe and triggers the guard. At most one SignalStop exists per
// process at a time (signal handlers are process-wide); the previous handlers are restored
// when it goes.
#include <atomic>
#include <csignal>
#include <thread>
#include <vector>

#include "mato/dds/waitset.hpp"

namespace mato::dds {

class SignalStop {
 public:
  explicit SignalStop(const Participant& participant, std::vector<int> signals = {SIGINT, SIGTERM});
  ~SignalStop();
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;

  const GuardCondition& guard() const { return guard_; }
  bool requested() const { return signal_ != 0; }
  // The signal that arrived first, 0 if none yet.
  int signal_number() const { return signal_; }

 private:
  void watch();

  GuardCondition guard_;
  std::vector<int> signals_;
  std::vector<struct sigaction> previous_;
  int pipe_[2] = {-1, -1};
  std::atomic<int> signal_{0};
  std::thread watcher_;
};

}  // namespace mato::dds
