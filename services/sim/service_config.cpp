#include "service_config.hpp"

#include <cmath>
#include <filesystem>

#include "mato/core/error.hpp"
#include "mato/core/yaml.hpp"

namespace mato::sim_service {

const char* to_string(ClockMode mode) {
  return mode == ClockMode::RealTime ? "realtime" : "lockstep";
}

ClockMode parse_clock_mode(const std::string& text) {
  if (text == "realtime") return ClockMode::RealTime;
  if (text == "lockstep") return ClockMode::LockStep;
  fail("clock must be 'realtime' or 'lockstep', got '{}'", text);
}

sim::SpawnMode parse_spawn_mode(const std::string& text) {
  if (text == "standing") return sim::SpawnMode::Standing;
  if (text == "air") return sim::SpawnMode::InAir;
  fail("spawn must be 'standing' or 'air', got '{}'", text);
}

ServiceConfig default_config(const motion::MotionSpec& spec) {
  ServiceConfig config;
  config.sim.gravity = spec.gravity;
  config.sim.contact.friction = spec.options.friction;
  if (spec.gravity.isZero(0.0)) {
    // A free-floating robot turns only by its angular momentum, which ODE's first-order step
    // drifts in proportion to the step (docs/sim.md, "Time step"): a quarter of the step, the
    // same 2 ms command period and 1 kHz RobotState.
    config.sim.time_step = kFreeFloatingTimeStep;
    config.steps_per_command = 8;
    config.publish_every = 4;
  }
  return config;
}

namespace {

double positive(const YamlNode& node, const char* key, double fallback) {
  const std::optional<YamlNode> child = node.find(key);
  if (!child) return fallback;
  const double x = child->as<double>();
  if (!(x > 0.0)) child->fail_here("must be > 0, got {}", x);
  return x;
}

int positive_int(const YamlNode& node, const char* key, int fallback) {
  const std::optional<YamlNode> child = node.find(key);
  if (!child) return fallback;
  const int x = child->as<int>();
  if (x < 1) child->fail_here("must be >= 1, got {}", x);
  return x;
}

std::uint64_t parse_seed(const YamlNode& node) {
  const std::string text = node.as<std::string>();
  try {
    return parse_perturbation_seed(text);
  } catch (const Error& e) {
    node.fail_here("{}", e.what());
  }
}

}  // namespace

std::uint64_t parse_perturbation_seed(const std::string& text) {
  std::size_t used = 0;
  unsigned long long value = 0;
  try {
    value = std::stoull(text, &used, 10);
  } catch (const std::exception&) {
    used = 0;
  }
  ensure(used == text.size() && !text.empty() && text[0] != '-',
         "perturbation seed must be a whole number in [0, 2^64), got '{}'", text);
  return value;
}

ServiceConfig load_service_config(const std::string& path, const ServiceConfig& defaults) {
  ServiceConfig config = defaults;
  const YamlNode root = YamlNode::load_file(path);
  root.expect_only_keys({"sim", "service", "perturbation", "dds"});
  if (const auto sim = root.find("sim")) config.sim = sim::parse_sim_config(*sim, config.sim);
  if (const auto s = root.find("service")) {
    s->expect_only_keys({"clock", "steps_per_command", "publish_every", "command_timeout", "spawn",
                         "drop_height", "hold_until_first_command", "log", "status_period",
                         "lockstep_resend", "duration", "estop_file"});
    if (const auto clock = s->find("clock")) {
      try {
        config.clock = parse_clock_mode(clock->as<std::string>());
      } catch (const Error& e) {
        clock->fail_here("{}", e.what());
      }
    }
    if (const auto spawn = s->find("spawn")) {
      try {
        config.spawn.mode = parse_spawn_mode(spawn->as<std::string>());
      } catch (const Error& e) {
        spawn->fail_here("{}", e.what());
      }
    }
    config.steps_per_command = positive_int(*s, "steps_per_command", config.steps_per_command);
    config.publish_every = positive_int(*s, "publish_every", config.publish_every);
    config.command_timeout = positive(*s, "command_timeout", config.command_timeout);
    if (const auto drop = s->find("drop_height")) {
      config.spawn.drop_height = drop->as<double>();
      if (config.spawn.drop_height < 0.0)
        drop->fail_here("must be >= 0, got {}", config.spawn.drop_height);
    }
    config.hold_until_first_command =
        s->get_or("hold_until_first_command", config.hold_until_first_command);
    if (const auto log = s->find("log")) config.log_path = log->as<std::string>();
    if (const auto file = s->find("estop_file")) {  // relative to this file, as the gateway's
      const std::filesystem::path p = file->as<std::string>();
      if (p.empty()) file->fail_here("must name a file");
      config.estop_file = (p.is_absolute() ? p : std::filesystem::path(path).parent_path() / p)
                              .lexically_normal()
                              .string();
    }
    config.status_period = positive(*s, "status_period", config.status_period);
    config.lockstep_resend = positive(*s, "lockstep_resend", config.lockstep_resend);
    if (const auto duration = s->find("duration")) {
      config.duration = duration->as<double>();
      if (config.duration < 0.0) duration->fail_here("must be >= 0, got {}", config.duration);
    }
  }
  if (const auto p = root.find("perturbation")) {
    p->expect_only_keys({"ranges", "seed", "record"});
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    const auto relative = [&](const std::string& file) {
      return std::filesystem::path(file).is_absolute() ? file : (dir / file).string();
    };
    if (const auto ranges = p->find("ranges"))
      config.perturbation_ranges = relative(ranges->as<std::string>());
    if (const auto seed = p->find("seed")) config.perturbation_seed = parse_seed(*seed);
    if (const auto record = p->find("record"))
      config.perturbation_record = relative(record->as<std::string>());
  }
  if (const auto dds = root.find("dds"))
    config.dds = dds::DomainConfig::from_yaml(*dds, std::filesystem::path(path).parent_path());
  validate(config);
  return config;
}

void validate(const ServiceConfig& config) {
  sim::validate(config.sim);
  ensure(config.steps_per_command >= 1 && config.steps_per_command <= kMaxStepsPerCommand,
         "mato-sim: steps_per_command must be in 1..{}, got {}", kMaxStepsPerCommand,
         config.steps_per_command);
  ensure(config.publish_every >= 1 && config.publish_every <= kMaxPublishEvery,
         "mato-sim: publish_every must be in 1..{}, got {}", kMaxPublishEvery,
         config.publish_every);
  ensure(
      config.command_timeout >= kMinCommandTimeout && config.command_timeout <= kMaxCommandTimeout,
      "mato-sim: command_timeout must be in [{}, {}] s, got {}", kMinCommandTimeout,
      kMaxCommandTimeout, config.command_timeout);
  ensure(config.spawn.drop_height >= 0.0 && config.spawn.drop_height <= kMaxSpawnDropHeight,
         "mato-sim: drop_height must be in [0, {}] m, got {}", kMaxSpawnDropHeight,
         config.spawn.drop_height);
  ensure(config.status_period > 0.0 && config.status_period <= kMaxPeriod,
         "mato-sim: status_period must be in (0, {}] s, got {}", kMaxPeriod, config.status_period);
  ensure(config.lockstep_resend > 0.0 && config.lockstep_resend <= kMaxPeriod,
         "mato-sim: lockstep_resend must be in (0, {}] s, got {}", kMaxPeriod,
         config.lockstep_resend);
  ensure(config.duration >= 0.0 && config.duration <= kMaxDuration,
         "mato-sim: duration must be in [0, {}] s, got {}", kMaxDuration, config.duration);
}

}  // namespace mato::sim_service
