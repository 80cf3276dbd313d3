// mato-wbd: the whole-body worker as a process (docs/planning.md). main parses, builds and
// turns errors into exit statuses (services/common/service_main.hpp): a bad config is one line
// on stderr, exit 2.
#include <string>

#include "command_line.hpp"
#include "service_main.hpp"
#include "wbd_worker.hpp"
#include "worker_config.hpp"

int main(int argc, char** argv) {
  mato::service::CommandLine command_line(
      "mato-wbd: whole-body worker (CentroidalReference in, WholeBodyReference out)", "mato-wbd");
  CLI::App& app = command_line.app();
  std::string config_path, robots, worker;
  int threads = 0;
  app.add_option("--config", config_path,
                 "mato-wbd config (YAML; services/wbd/mato-wbd.yaml documents it)");
  app.add_option("--robots", robots,
                 "directory of robot YAMLs (deploy/robots); overrides the config's");
  app.add_option("--worker", worker, "worker name (default <host>/<pid>)");
  app.add_option("--threads", threads, "threads for the whole-body derivatives")
      ->check(mato::service::whole_number_in(1, mato::wbd_service::kMaxThreads));
  if (const auto exit_status = command_line.parse(argc, argv)) return *exit_status;

  using namespace mato::wbd_service;
  const auto config = mato::service::build_config(command_line.process(), [&] {
    WorkerConfig c;
    if (!config_path.empty()) c = load_worker_config(config_path);
    if (!robots.empty()) c.robots_dir = robots;
    if (!worker.empty()) c.worker = worker;
    if (threads > 0) c.threads = threads;
    validate(c);
    return c;
  });
  if (!config) return mato::service::kExitBadConfig;
  // A shutdown does not wait for a solve (only its plan's PlanCancel stops one); rather than hold
  // it for minutes, leave at once (mato-cen has been told WORKER_STOPPING and fails or reassigns
  // the plan).
  return mato::service::run_stoppable_service<WbdWorker>(command_line.process(), *config);
}
