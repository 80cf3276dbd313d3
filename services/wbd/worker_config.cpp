#include "worker_config.hpp"

#include <filesystem>

#include "mato/core/error.hpp"
#include "mato/core/yaml.hpp"

namespace mato::wbd_service {

WorkerConfig load_worker_config(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path);
  root.expect_only_keys({"robots", "worker", "heartbeat_period", "threads", "warm_start_plans", "dds"});
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  WorkerConfig c;
  if (auto robots = root.find("robots")) {
    const std::filesystem::path p = robots->as<std::string>();
    c.robots_dir = (p.is_relative() ? dir / p : p).lexically_normal().string();
  }
  c.worker = root.get_or("worker", c.worker);
  if (auto node = root.find("heartbeat_period")) {
    c.heartbeat_period = node->as<double>();
    if (!(c.heartbeat_period >= 0.01 && c.heartbeat_period <= 10.0)) node->fail_here("must be in [0.01, 10] s");
  }
  if (auto node = root.find("threads")) {
    c.threads = node->as<int>();
    if (c.threads < 1 || c.threads > 64) node->fail_here("must be in 1..64");
  }
  if (auto node = root.find("warm_start_plans")) {
    c.warm_start_plans = node->as<int>();
    if (c.warm_start_plans < 0 || c.warm_start_plans > 1000) node->fail_here("must be in 0..1000");
  }
  if (auto dds = root.find("dds")) c.dds = dds::DomainConfig::from_yaml(*dds, dir);
  return c;
}

void validate(const WorkerConfig& c) {
  ensure(!c.robots_dir.empty(), "mato-wbd: no robots directory (give --robots or `robots:` in the config)");
  ensure(c.heartbeat_period >= 0.01 && c.heartbeat_period <= 10.0, "mato-wbd: heartbeat_period {} s is not in [0.01, 10]",
         c.heartbeat_period);
  ensure(c.threads >= 1, "mato-wbd: threads must be at least 1");
  ensure(c.warm_start_plans >= 0, "mato-wbd: warm_start_plans must not be negative");
  ensure(c.worker.size() < 64, "mato-wbd: worker name '{}' is longer than 63 characters", c.worker);
}

}  // namespace mato::wbd_service
