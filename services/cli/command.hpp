#pragma once
// One `mato <subcommand>`: it declares its options on its own CLI11 sub-app, then runs.
// Adding a subcommand = one <name>_command.cpp with a make_<name>_command() factory, one line
// in the registry in main.cpp, one source in CMakeLists.txt.
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

namespace mato::cli {

class Command {
 public:
  virtual ~Command() = default;
  virtual std::string name() const = 0;
  virtual std::string summary() const = 0;
  // Declares options and arguments on `app`, bound to members of the command.
  virtual void configure(CLI::App& app) = 0;
  // Runs after a successful parse; the return value is the process exit status.
  virtual int run() = 0;
};

std::unique_ptr<Command> make_model_command();
std::unique_ptr<Command> make_report_command();
std::unique_ptr<Command> make_view_command();
std::unique_ptr<Command> make_execute_command();
std::unique_ptr<Command> make_check_command();
std::unique_ptr<Command> make_campaign_command();
std::unique_ptr<Command> make_estop_command();
std::unique_ptr<Command> make_arm_command();
std::unique_ptr<Command> make_status_command();

}  // namespace mato::cli
