// `mato check PLAN.json [--motion SPEC] [--robots DIR] [--json]`: judges a plan file with the
// independent checker (mato::check, docs/check.md) and prints one row per check.
#include <cstdio>
#include <iostream>

#include "check_report_json.hpp"
#include "command.hpp"
#include "mato/check/report.hpp"
#include "plan_file_check.hpp"

namespace mato::cli {
namespace {

constexpr const char* kDescription =
    R"(Re-derives the plan's physics from the robot model (dynamics residual of every knot interval,
touchdown impulses, stance and swing feet against the terrain, friction cone, lift-off,
joint limits and the torque-speed line) and prints the worst value of each check against its
bound (docs/check.md). The motion spec gives terrain, friction, gravity and the contact
schedule: --motion FILE, or else deploy/motions/<the plan's motion name>.yaml.
--json prints the report as one JSON object instead of the table.
Exit status: 0 when every check passes, 1 when one fails, 2 for bad arguments or files.)";

class CheckCommand final : public Command {
 public:
  std::string name() const override { return "check"; }
  std::string summary() const override {
    return "judge a plan file: dynamics, contacts, forces and joint limits re-derived from the model";
  }

  void configure(CLI::App& app) override {
    app.footer(kDescription);
    app.add_option("plan", plan_path_,
                   "plan file (mato.trajectory JSON, e.g. from mato plan --out)")
        ->required();
    app.add_option("--motion", motion_,
                   "motion spec file, or a motion name in deploy/motions (default: the plan's)");
    app.add_option("--robots", robots_dir_,
                   "robot directory (default: robots/ beside the motion's folder)");
    app.add_flag("--json", json_, "print the report as JSON");
  }

  int run() override {
    const CheckedPlan checked = check_plan_file(plan_path_, motion_, robots_dir_);
    if (json_) {
      std::cout << check_report_json(checked.report).dump(2) << std::endl;
    } else {
      std::cout << check::format_table(checked.report) << std::flush;
    }
    return checked.report.passed() ? 0 : 1;
  }

 private:
  std::string plan_path_;
  std::string motion_;
  std::string robots_dir_;
  bool json_ = false;
};

}  // namespace

std::unique_ptr<Command> make_check_command() { return std::make_unique<CheckCommand>(); }

}  // namespace mato::cli
