#include "service_main.hpp"

#include <cstdio>

#include "command_line.hpp"
#include "mato/core/log.hpp"
#include "user_signals.hpp"

namespace mato::service {

CommandLine::CommandLine(const std::string& description, const std::string& process)
    : process_(process), app_(description, process) {}

std::optional<int> CommandLine::parse(int argc, char** argv) {
  app_.add_option("--log-level", log_level_, "trace, debug, info, warn, error, off")
      ->capture_default_str();
  add_version_flag(app_);
  if (const auto status = parse_command_line(app_, argc, argv)) return status;
  try {
    setup_logging(process_, log_level_);
  } catch (const std::exception& e) {  // an unknown --log-level
    print_failure(process_, e);
    return kExitBadConfig;
  }
  return std::nullopt;
}

void print_failure(const std::string& process, const std::exception& error) {
  std::fprintf(stderr, "%s: %s\n", process.c_str(), error.what());
}

int block_user_signals_or_fail(const std::string& process) {
  return run_or_fail(process, [] {
    block_user_signals();
    return 0;
  });
}

}  // namespace mato::service
