#include "cen_config.hpp"

#include <filesystem>

#include "mato/core/error.hpp"
#include "mato/core/yaml.hpp"
#include "mato/dds/messages.hpp"

namespace mato::cen_service {

namespace {
double seconds_in(const YamlNode& root, const std::string& key, double fallback,
                  limits::Seconds range) {
  const auto node = root.find(key);
  if (!node) return fallback;
  const double value = node->as<double>();
  if (!(value >= range.lo && value <= range.hi))
    node->fail_here("must be in [{}, {}] s", range.lo, range.hi);
  return value;
}

void ensure_in(double value, limits::Seconds range, const char* name) {
  ensure(value >= range.lo && value <= range.hi, "mato-cen: {} = {} s is outside [{}, {}] s", name,
         value, range.lo, range.hi);
}

int count_in(const YamlNode& root, const std::string& key, int fallback, int lo, int hi) {
  const auto node = root.find(key);
  if (!node) return fallback;
  const int value = node->as<int>();
  if (value < lo || value > hi) node->fail_here("must be in {}..{}, got {}", lo, hi, value);
  return value;
}
}  // namespace

CenConfig load_cen_config(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path);
  root.expect_only_keys({"robots", "motions", "planner", "planner_timeout", "claim_window",
                         "worker_timeout", "worker_wait", "wbd_timeout", "status_period",
                         "keep_plans", "max_queue", "client_queue", "max_iterations", "max_knots",
                         "tolerances", "dds"});
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  CenConfig c;
  if (auto robots = root.find("robots")) {
    const std::filesystem::path p = robots->as<std::string>();
    c.robots_dir = (p.is_relative() ? dir / p : p).lexically_normal().string();
  }
  if (auto motions = root.find("motions")) {
    const std::filesystem::path p = motions->as<std::string>();
    c.motions_dir = (p.is_relative() ? dir / p : p).lexically_normal().string();
  }
  if (auto planner = root.find("planner")) c.planner = planner->as<std::string>();
  c.planner_timeout =
      seconds_in(root, "planner_timeout", c.planner_timeout, limits::kPlannerTimeout);
  c.claim_window = seconds_in(root, "claim_window", c.claim_window, limits::kClaimWindow);
  c.worker_timeout = seconds_in(root, "worker_timeout", c.worker_timeout, limits::kWorkerTimeout);
  c.worker_wait = seconds_in(root, "worker_wait", c.worker_wait, limits::kWorkerWait);
  c.wbd_timeout = seconds_in(root, "wbd_timeout", c.wbd_timeout, limits::kWbdTimeout);
  c.status_period = seconds_in(root, "status_period", c.status_period, limits::kStatusPeriod);
  if (auto node = root.find("keep_plans")) {
    c.keep_plans = node->as<int>();
    if (c.keep_plans < 1 || c.keep_plans > 10000) node->fail_here("must be in 1..10000");
  }
  if (auto node = root.find("max_queue")) {
    c.max_queue = node->as<int>();
    if (c.max_queue < 1 || c.max_queue > 10000) node->fail_here("must be in 1..10000");
  }
  c.client_queue = count_in(root, "client_queue", c.client_queue, 1, c.max_queue);
  c.max_iterations = count_in(root, "max_iterations", c.max_iterations, 1, kMaxIterations);
  c.max_knots = count_in(root, "max_knots", c.max_knots, 2, static_cast<int>(mato_msg_MAX_KNOTS));
  if (auto node = root.find("tolerances")) {
    node->expect_only_keys({"com", "ee", "am"});
    consensus::Tolerances t{node->get<double>("com"), node->get<double>("ee"),
                            node->get<double>("am")};
    if (!(t.com >= 0 && t.ee >= 0 && t.am >= 0)) node->fail_here("tolerances must be non-negative");
    c.tolerances = t;
  }
  if (auto dds = root.find("dds")) c.dds = dds::DomainConfig::from_yaml(*dds, dir);
  return c;
}

void validate(const CenConfig& c) {
  ensure(!c.robots_dir.empty(),
         "mato-cen: no robots directory (give --robots or `robots:` in the config)");
  // Named motions are optional (a request may carry its motion), but a directory that was
  // named and is not there is a deployment mistake: refuse rather than refuse every name later.
  ensure(
      c.motions_dir.empty() || std::filesystem::is_directory(c.motions_dir),
      "mato-cen: motions directory '{}' does not exist (fix --motions or `motions:` in the config; "
      "omit both to plan only requests that carry their motion)",
      c.motions_dir);
  ensure_in(c.planner_timeout, limits::kPlannerTimeout, "planner_timeout");
  ensure_in(c.claim_window, limits::kClaimWindow, "claim_window");
  ensure_in(c.worker_timeout, limits::kWorkerTimeout, "worker_timeout");
  ensure_in(c.worker_wait, limits::kWorkerWait, "worker_wait");
  ensure_in(c.wbd_timeout, limits::kWbdTimeout, "wbd_timeout");
  ensure_in(c.status_period, limits::kStatusPeriod, "status_period");
  ensure(c.planner.size() < 64, "mato-cen: the planner name '{}' is longer than 63 bytes",
         c.planner);
  ensure(c.keep_plans >= 1 && c.max_queue >= 1,
         "mato-cen: keep_plans and max_queue must be at least 1");
  ensure(c.client_queue >= 1 && c.client_queue <= c.max_queue,
         "mato-cen: client_queue {} must be in 1..max_queue ({})", c.client_queue, c.max_queue);
  ensure(c.max_iterations >= 1 && c.max_iterations <= kMaxIterations,
         "mato-cen: max_iterations {} must be in 1..{}", c.max_iterations, kMaxIterations);
  ensure(c.max_knots >= 2 && c.max_knots <= static_cast<int>(mato_msg_MAX_KNOTS),
         "mato-cen: max_knots {} must be in 2..{}", c.max_knots, mato_msg_MAX_KNOTS);
}

}  // namespace mato::cen_service
