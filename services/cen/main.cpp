// mato-cen: the planning front as a process (docs/planning.md). main parses, builds and turns
// errors into exit statuses: a bad config is one line on stderr, exit 2.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "cen_config.hpp"
#include "cen_service.hpp"
#include "mato/core/log.hpp"
#include "mato/core/systemd_notify.hpp"
#include "mato/dds/participant.hpp"
#include "mato/dds/signal_stop.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mato-cen: planning front (PlanRequest in; PlanStatus, Trajectory out; WBD on mato-wbd)", "mato-cen"};
  std::string config_path, robots, motions, log_level = "info";
  double worker_timeout = 0.0, worker_wait = -1.0;
  app.add_option("--config", config_path, "mato-cen config (YAML; services/cen/mato-cen.yaml documents it)");
  app.add_option("--robots", robots, "directory of robot YAMLs (deploy/robots); overrides the config's");
  app.add_option("--motions", motions, "directory of motion YAMLs that requests may name (deploy/motions)");
  app.add_option("--worker-timeout", worker_timeout, "s of heartbeat silence after which a worker is dead");
  app.add_option("--worker-wait", worker_wait, "s a plan waits for a free worker");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  mato::setup_logging("mato-cen", log_level);

  using namespace mato::cen_service;
  CenConfig config;
  try {
    if (!config_path.empty()) config = load_cen_config(config_path);
    if (!robots.empty()) config.robots_dir = robots;
    if (!motions.empty()) config.motions_dir = motions;
    if (worker_timeout > 0) config.worker_timeout = worker_timeout;
    if (worker_wait >= 0) config.worker_wait = worker_wait;
    validate(config);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mato-cen: %s\n", e.what());
    return 2;
  }
  bool abandoned = false;
  int status = 1;
  try {
    mato::SystemdNotifier notifier;
    mato::dds::Participant participant(config.dds);
    mato::dds::SignalStop stop(participant);
    CenService service(config, participant);
    status = service.run(stop, notifier, abandoned);
    // An Ipopt solve cannot be interrupted; rather than hold shutdown for a minute, leave now.
    if (abandoned) std::_Exit(status);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mato-cen: %s\n", e.what());
    return 1;
  }
  return status;
}
