#pragma once
// The start-up and shutdown a service's main shares (docs/ARCHITECTURE.md, Services): the
// command line with --log-level and logging named after the process, a bad config as one line
// on stderr and exit 2, a failure at run time as one line and exit 1, and for the services run
// as `Type=notify` with a SIGINT/SIGTERM stop, the whole life from participant to shutdown.
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "mato/core/systemd_notify.hpp"
#include "mato/dds/participant.hpp"
#include "mato/dds/signal_stop.hpp"

namespace mato::service {

inline constexpr int kExitFailed = 1;     // the service failed while running
inline constexpr int kExitBadConfig = 2;  // the command line or a file it names is wrong

// A service's command line. Add the service's own options to app(), then parse().
class CommandLine {
 public:
  CommandLine(const std::string& description, const std::string& process);

  CLI::App& app() { return app_; }
  const std::string& process() const { return process_; }

  // Adds --log-level (after the service's own options) and --version, parses
  // (command_line.hpp), and sets up logging named after the process. Returns the exit status
  // when main should end here (--help, --version: 0; a bad argument, printed: 2), nothing when
  // the service goes on.
  std::optional<int> parse(int argc, char** argv);

 private:
  std::string process_;
  CLI::App app_;
  std::string log_level_ = "info";
};

// "<process>: <what>" on stderr.
void print_failure(const std::string& process, const std::exception& error);

// The config `build` returns, or nothing when it throws (printed; main returns kExitBadConfig).
template <class Build>
auto build_config(const std::string& process, Build&& build) -> std::optional<decltype(build())> {
  try {
    return build();
  } catch (const std::exception& e) {
    print_failure(process, e);
    return std::nullopt;
  }
}

// The exit status `body` returns, or kExitFailed when it throws (printed).
template <class Body> int run_or_fail(const std::string& process, Body&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    print_failure(process, e);
    return kExitFailed;
  }
}

// For main, before any thread exists: blocks SIGUSR1/SIGUSR2 (user_signals.hpp) in every
// thread to come. Returns kExitFailed when they cannot be blocked (printed), 0 otherwise.
int block_user_signals_or_fail(const std::string& process);

// A planning service's whole life: systemd notifications, the participant of config.dds,
// SIGINT/SIGTERM as the waitset's stop, then Service(config, participant).run(stop, notifier,
// abandoned). When run had to abandon a solve that did not stop within its wait, the process
// leaves at once (std::_Exit) rather than hold shutdown for as long as the solve takes.
template <class Service, class Config>
int run_stoppable_service(const std::string& process, const Config& config) {
  return run_or_fail(process, [&] {
    bool abandoned = false;
    SystemdNotifier notifier;
    dds::Participant participant(config.dds);
    dds::SignalStop stop(participant);
    Service service(config, participant);
    const int status = service.run(stop, notifier, abandoned);
    if (abandoned) std::_Exit(status);
    return status;
  });
}

}  // namespace mato::service
