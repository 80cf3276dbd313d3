#include "worker_config.hpp"

#include <filesystem>

#include "mato/core/error.hpp"
#include "mato/core/yaml.hpp"

namespace mato::wbd_service {

namespace {

constexpr int kMaxFddpIterations = 100000;

void read_solver(const YamlNode& solver, consensus::ConsensusOptions& o) {
  solver.expect_only_keys({"fddp_iterations", "intermediate_fddp_iterations", "warm_start"});
  if (auto node = solver.find("fddp_iterations")) {
    o.wholebody.fddp.max_iterations = node->as<int>();
    if (o.wholebody.fddp.max_iterations < 1 || o.wholebody.fddp.max_iterations > kMaxFddpIterations)
      node->fail_here("must be in 1..{}", kMaxFddpIterations);
  }
  if (auto node = solver.find("intermediate_fddp_iterations")) {
    o.intermediate_fddp_iterations = node->as<int>();
    if (o.intermediate_fddp_iterations < 0 || o.intermediate_fddp_iterations > kMaxFddpIterations)
      node->fail_here("must be in 0..{} (0: the full budget)", kMaxFddpIterations);
  }
  if (auto node = solver.find("warm_start")) o.warm_start_wholebody = node->as<bool>();
}

}  // namespace

WorkerConfig load_worker_config(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path);
  root.expect_only_keys(
      {"robots", "worker", "heartbeat_period", "threads", "warm_start_plans", "solver", "dds"});
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  WorkerConfig c;
  if (auto robots = root.find("robots")) {
    const std::filesystem::path p = robots->as<std::string>();
    c.robots_dir = (p.is_relative() ? dir / p : p).lexically_normal().string();
  }
  c.worker = root.get_or("worker", c.worker);
  if (auto node = root.find("heartbeat_period")) {
    c.heartbeat_period = node->as<double>();
    if (!(c.heartbeat_period >= 0.01 && c.heartbeat_period <= 10.0))
      node->fail_here("must be in [0.01, 10] s");
  }
  if (auto node = root.find("threads")) {
    c.threads = node->as<int>();
    if (c.threads < 1 || c.threads > kMaxThreads) node->fail_here("must be in 1..{}", kMaxThreads);
  }
  if (auto node = root.find("warm_start_plans")) {
    c.warm_start_plans = node->as<int>();
    if (c.warm_start_plans < 0 || c.warm_start_plans > 1000) node->fail_here("must be in 0..1000");
  }
  if (auto solver = root.find("solver")) read_solver(*solver, c.consensus);
  if (auto dds = root.find("dds")) c.dds = dds::DomainConfig::from_yaml(*dds, dir);
  return c;
}

void validate(const WorkerConfig& c) {
  ensure(!c.robots_dir.empty(),
         "mato-wbd: no robots directory (give --robots or `robots:` in the config)");
  ensure(c.heartbeat_period >= 0.01 && c.heartbeat_period <= 10.0,
         "mato-wbd: heartbeat_period {} s is not in [0.01, 10]", c.heartbeat_period);
  ensure(c.threads >= 1 && c.threads <= kMaxThreads, "mato-wbd: threads {} must be in 1..{}",
         c.threads, kMaxThreads);
  ensure(c.warm_start_plans >= 0, "mato-wbd: warm_start_plans must not be negative");
  ensure(c.worker.size() < 64, "mato-wbd: worker name '{}' is longer than 63 characters", c.worker);
  ensure(c.consensus.wholebody.fddp.max_iterations >= 1,
         "mato-wbd: solver.fddp_iterations must be at least 1");
  consensus::wholebody_options_for(c.consensus, true);  // the intermediate budget
}

}  // namespace mato::wbd_service
