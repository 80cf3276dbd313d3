// `mato`: the user's command line. Each subcommand is a mato::cli::Command from the registry
// below; main only parses, dispatches and turns errors into exit statuses.
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command.hpp"
#include "command_line.hpp"
#include "mato/centroidal/ordering.hpp"
#include "mato/core/error.hpp"
#include "mato/core/log.hpp"
#include "plan_command.hpp"

namespace {

std::vector<std::unique_ptr<mato::cli::Command>> make_commands() {
  std::vector<std::unique_ptr<mato::cli::Command>> commands;
  commands.push_back(mato::cli::make_model_command());
  commands.push_back(mato::cli::make_plan_command());
  commands.push_back(mato::cli::make_report_command());
  commands.push_back(mato::cli::make_view_command());
  commands.push_back(mato::cli::make_execute_command());
  commands.push_back(mato::cli::make_check_command());
  commands.push_back(mato::cli::make_campaign_command());
  commands.push_back(mato::cli::make_estop_command());
  commands.push_back(mato::cli::make_arm_command());
  commands.push_back(mato::cli::make_status_command());
  return commands;
}

}  // namespace

int main(int argc, char** argv) {
  // Before any thread: `plan --local` orders its KKT systems reproducibly.
  mato::centroidal::run_scotch_on_one_thread();
  CLI::App app{"mato: momentum-aware trajectory optimization and MPC for quadrupeds", "mato"};
  app.require_subcommand(1);
  std::string log_level = "info";
  app.add_option("--log-level", log_level,
                 "stderr log level of the libraries (trace, debug, info, warn, error, off); debug "
                 "shows each CEN solve and every FDDP iteration of `plan --local`")
      ->capture_default_str();
  auto commands = make_commands();
  std::vector<std::pair<CLI::App*, mato::cli::Command*>> subapps;
  for (auto& command : commands) {
    CLI::App* sub = app.add_subcommand(command->name(), command->summary());
    command->configure(*sub);
    subapps.emplace_back(sub, command.get());
  }
  mato::service::add_version_flag(app);
  // --help, --version: 0; a bad argument: one line naming it, 2 (command_line.hpp).
  if (const auto status = mato::service::parse_command_line(app, argc, argv)) return *status;
  try {
    mato::setup_logging("mato", log_level);
  } catch (const std::exception& e) {  // an unknown --log-level
    std::fprintf(stderr, "mato: %s\n", e.what());
    return 2;
  }
  try {
    for (auto& [sub, command] : subapps) {
      if (sub->parsed()) return command->run();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mato: %s\n", e.what());
    return 2;
  }
  return 2;
}
