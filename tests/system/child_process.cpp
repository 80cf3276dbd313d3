#include "child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "mato/core/error.hpp"

namespace mato::test {

ChildProcess::ChildProcess(const std::string& executable, const std::vector<std::string>& args) {
  int in[2], out[2];
  if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0)
    fail("pipe2: {}", std::strerror(errno));
  // Everything the child needs is prepared before fork: after it only async-signal-safe calls.
  std::vector<std::string> argv_strings{executable};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  // State that services keep across restarts (e-stop latch, executed plan ids) goes to a fresh
  // directory per child, unless the test chose one (STATE_DIRECTORY set: a restart test).
  const char* chosen = std::getenv("STATE_DIRECTORY");
  std::string state_env;
  if (chosen == nullptr || *chosen == '\0') {
    std::string pattern = (std::filesystem::temp_directory_path() / "mato-state-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) fail("mkdtemp: {}", std::strerror(errno));
    state_dir_ = pattern;
    state_env = "STATE_DIRECTORY=" + pattern;
  }
  std::vector<char*> envp;
  for (char** e = environ; *e != nullptr; ++e) envp.push_back(*e);
  if (!state_env.empty()) envp.push_back(state_env.data());
  envp.push_back(nullptr);

  pid_ = fork();
  if (pid_ < 0) fail("fork: {}", std::strerror(errno));
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(126);  // the parent died before prctl took effect
    dup2(in[0], STDIN_FILENO);
    dup2(out[1], STDOUT_FILENO);
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  stdin_fd_ = in[1];
  stdout_fd_ = out[0];
}

ChildProcess::~ChildProcess() {
  kill_and_reap();
  if (stdin_fd_ >= 0) close(stdin_fd_);
  if (stdout_fd_ >= 0) close(stdout_fd_);
  std::error_code ignored;
  if (!state_dir_.empty()) std::filesystem::remove_all(state_dir_, ignored);
}

std::optional<std::string> ChildProcess::read_line(Nanoseconds timeout) {
  const Nanoseconds deadline = monotonic_ns() + timeout;
  for (;;) {
    if (const auto newline = buffer_.find('\n'); newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      return line;
    }
    const Nanoseconds left = deadline - monotonic_ns();
    if (left <= 0) return std::nullopt;
    pollfd fd{stdout_fd_, POLLIN, 0};
    const int ready = poll(&fd, 1, static_cast<int>(left / 1'000'000) + 1);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // timeout: re-checked above
    char chunk[4096];
    const ssize_t n = read(stdout_fd_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;  // the child closed its output
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

void ChildProcess::write_line(const std::string& line) {
  const std::string text = line + "\n";
  ensure(write(stdin_fd_, text.data(), text.size()) == static_cast<ssize_t>(text.size()),
         "writing to child {}: {}", pid_, std::strerror(errno));
}

void ChildProcess::send_signal(int signal_number) {
  if (!exit_status_) kill(pid_, signal_number);
}

std::optional<int> ChildProcess::wait_exit(Nanoseconds timeout) {
  const Nanoseconds deadline = monotonic_ns() + timeout;
  while (!exit_status_) {
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    } else if (r < 0 && errno != EINTR) {
      fail("waitpid({}): {}", pid_, std::strerror(errno));
    } else {
      if (monotonic_ns() >= deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  return exit_status_;
}

void ChildProcess::kill_and_reap() {
  if (pid_ <= 0 || exit_status_) return;
  kill(pid_, SIGKILL);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  exit_status_ = 128 + SIGKILL;
}

}  // namespace mato::test
