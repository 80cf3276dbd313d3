// mato-wbd: the whole-body worker as a process (docs/planning.md). main parses, builds and
// turns errors into exit statuses: a bad config is one line on stderr, exit 2.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "mato/core/log.hpp"
#include "mato/core/systemd_notify.hpp"
#include "mato/dds/participant.hpp"
#include "mato/dds/signal_stop.hpp"
#include "wbd_worker.hpp"
#include "worker_config.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mato-wbd: whole-body worker (CentroidalReference in, WholeBodyReference out)", "mato-wbd"};
  std::string config_path, robots, worker, log_level = "info";
  int threads = 0;
  app.add_option("--config", config_path, "mato-wbd config (YAML; services/wbd/mato-wbd.yaml documents it)");
  app.add_option("--robots", robots, "directory of robot YAMLs (deploy/robots); overrides the config's");
  app.add_option("--worker", worker, "worker name (default <host>/<pid>)");
  app.add_option("--threads", threads, "threads for the whole-body derivatives");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  mato::setup_logging("mato-wbd", log_level);

  using namespace mato::wbd_service;
  WorkerConfig config;
  try {
    if (!config_path.empty()) config = load_worker_config(config_path);
    if (!robots.empty()) config.robots_dir = robots;
    if (!worker.empty()) config.worker = worker;
    if (threads > 0) config.threads = threads;
    validate(config);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mato-wbd: %s\n", e.what());
    return 2;
  }
  bool abandoned = false;
  int status = 1;
  try {
    mato::SystemdNotifier notifier;
    mato::dds::Participant participant(config.dds);
    mato::dds::SignalStop stop(participant);
    WbdWorker service(config, participant);
    status = service.run(stop, notifier, abandoned);
    // A solve cannot be interrupted; rather than hold shutdown for minutes, leave now (mato-cen
    // has been told WORKER_STOPPING and fails or reassigns the plan).
    if (abandoned) std::_Exit(status);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mato-wbd: %s\n", e.what());
    return 1;
  }
  return status;
}
