// mato-cen: the planning front as a process (docs/planning.md). main parses, builds and turns
// errors into exit statuses (services/common/service_main.hpp): a bad config is one line on
// stderr, exit 2.
#include <string>

#include "cen_config.hpp"
#include "cen_service.hpp"
#include "command_line.hpp"
#include "mato/centroidal/ordering.hpp"
#include "service_main.hpp"

int main(int argc, char** argv) {
  // Before any thread (DDS starts its own): every plan orders its KKT systems reproducibly.
  mato::centroidal::run_scotch_on_one_thread();
  mato::service::CommandLine command_line(
      "mato-cen: planning front (PlanRequest in; PlanStatus, Trajectory out; WBD on mato-wbd)",
      "mato-cen");
  CLI::App& app = command_line.app();
  std::string config_path, robots, motions, planner;
  double worker_timeout = 0.0, worker_wait = -1.0, planner_timeout = 0.0;
  app.add_option("--config", config_path,
                 "mato-cen config (YAML; services/cen/mato-cen.yaml documents it)");
  app.add_option("--robots", robots,
                 "directory of robot YAMLs (deploy/robots); overrides the config's");
  app.add_option("--motions", motions,
                 "directory of motion YAMLs that requests may name (deploy/motions)");
  app.add_option("--planner", planner,
                 "this mato-cen's name among the planners of the domain (default <host>/<pid>)");
  using mato::service::seconds_in;
  using namespace mato::cen_service::limits;
  app.add_option(
         "--planner-timeout", planner_timeout,
         "s of heartbeat silence after which another mato-cen is dead (default: the config's, else 3)")
      ->check(seconds_in(kPlannerTimeout.lo, kPlannerTimeout.hi));
  app.add_option(
         "--worker-timeout", worker_timeout,
         "s of heartbeat silence after which a worker is dead (default: the config's, else 3)")
      ->check(seconds_in(kWorkerTimeout.lo, kWorkerTimeout.hi));
  app.add_option("--worker-wait", worker_wait,
                 "s a plan waits for a free worker (default: the config's, else 30)")
      ->check(seconds_in(kWorkerWait.lo, kWorkerWait.hi));
  if (const auto exit_status = command_line.parse(argc, argv)) return *exit_status;

  using namespace mato::cen_service;
  const auto config = mato::service::build_config(command_line.process(), [&] {
    CenConfig c;
    if (!config_path.empty()) c = load_cen_config(config_path);
    if (!robots.empty()) c.robots_dir = robots;
    if (!motions.empty()) c.motions_dir = motions;
    if (!planner.empty()) c.planner = planner;
    if (planner_timeout > 0) c.planner_timeout = planner_timeout;
    if (worker_timeout > 0) c.worker_timeout = worker_timeout;
    if (worker_wait >= 0) c.worker_wait = worker_wait;
    validate(c);
    return c;
  });
  if (!config) return mato::service::kExitBadConfig;
  // Stopping cancels the running plan: a CEN solve stops after its Ipopt iteration in progress
  // (SolverSettings::keep_going). One still running after the wait is abandoned: leave at once
  // rather than hold shutdown for it.
  return mato::service::run_stoppable_service<CenService>(command_line.process(), *config);
}
