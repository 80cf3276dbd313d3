#pragma once
// A helper process started by a system test: its stdin and stdout are pipes to the test,
// stderr is shared (logs show up in the test output). It never outlives the test: the
// destructor kills and reaps it, and the kernel kills it if the test process dies first
// (PR_SET_PDEATHSIG). Every wait takes a timeout.
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

#include "mato/core/clock.hpp"

namespace mato::test {

class ChildProcess {
 public:
  // The child gets a fresh, empty STATE_DIRECTORY of its own (removed with this object) unless
  // the environment already sets one.
  ChildProcess(const std::string& executable, const std::vector<std::string>& args);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // The next line the child printed (without the newline); nullopt on timeout or end of output.
  std::optional<std::string> read_line(Nanoseconds timeout);
  void write_line(const std::string& line);
  void send_signal(int signal_number);
  // Exit status once the child ended (128 + n if killed by signal n); nullopt on timeout.
  std::optional<int> wait_exit(Nanoseconds timeout);

 private:
  void kill_and_reap();

  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int stdout_fd_ = -1;
  std::string buffer_;
  std::optional<int> exit_status_;
  std::string
      state_dir_;  // the child's STATE_DIRECTORY when the test set none (removed at the end)
};

}  // namespace mato::test
