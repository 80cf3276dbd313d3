#include "subprocess.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <thread>

#include "mato/core/error.hpp"

extern char** environ;

namespace mato::cli {

namespace {

std::optional<int> status_of(int raw) {
  if (WIFEXITED(raw)) return WEXITSTATUS(raw);
  if (WIFSIGNALED(raw)) return 128 + WTERMSIG(raw);
  return std::nullopt;
}

}  // namespace

Subprocess::Subprocess(const std::string& executable, const std::vector<std::string>& args,
                       const std::vector<std::string>& environment_overrides,
                       const std::string& output_file) {
  ensure(::access(executable.c_str(), X_OK) == 0, "cannot run '{}': not an executable file",
         executable);
  // Everything the child needs is prepared before fork: after it, only async-signal-safe calls.
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string key = entry.substr(0, entry.find('='));
    bool overridden = false;
    for (const std::string& o : environment_overrides)
      overridden = overridden || o.substr(0, o.find('=')) == key;
    if (!overridden) env_strings.push_back(entry);
  }
  env_strings.insert(env_strings.end(), environment_overrides.begin(), environment_overrides.end());
  std::vector<char*> envp, argv;
  for (std::string& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> arg_strings{executable};
  arg_strings.insert(arg_strings.end(), args.begin(), args.end());
  for (std::string& s : arg_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  const int out = ::open(output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  ensure(out >= 0, "cannot write '{}': {}", output_file, std::strerror(errno));
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
    ::dup2(out, STDOUT_FILENO);
    ::dup2(out, STDERR_FILENO);
    // The CLI may block signals in its threads; a service must start with none blocked.
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  ::close(out);
  ensure(pid_ > 0, "cannot start '{}': {}", executable, std::strerror(errno));
}

Subprocess::~Subprocess() {
  if (pid_ <= 0 || exit_status_) return;
  signal(SIGTERM);
  if (!wait_exit(5'000'000'000)) {
    signal(SIGKILL);
    wait_exit(5'000'000'000);
  }
}

bool Subprocess::running() {
  if (exit_status_) return false;
  int raw = 0;
  if (::waitpid(pid_, &raw, WNOHANG) == pid_) exit_status_ = status_of(raw).value_or(255);
  return !exit_status_;
}

void Subprocess::signal(int signal_number) {
  if (running()) ::kill(pid_, signal_number);
}

std::optional<int> Subprocess::wait_exit(Nanoseconds timeout) {
  const Nanoseconds deadline = monotonic_ns() + timeout;
  while (running()) {
    if (monotonic_ns() > deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return exit_status_;
}

}  // namespace mato::cli
