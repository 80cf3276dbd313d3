// Perturbation ranges from YAML, their checks, and an instance as one line of JSON.
#include <cmath>
#include <sstream>

#include "mato/core/error.hpp"
#include "mato/sim/perturbation.hpp"

namespace mato::sim {

namespace {

void check_width(double width, const char* field, double below) {
  ensure(std::isfinite(width) && width >= 0.0 && width < below,
         "perturbation: {} must be in [0, {}), got {}", field, below, width);
}

void check_range(const UniformRange& r, const char* field, double lower) {
  ensure(std::isfinite(r.min) && std::isfinite(r.max) && r.min <= r.max,
         "perturbation: {} needs finite min <= max, got [{}, {}]", field, r.min, r.max);
  ensure(r.min >= lower, "perturbation: {}.min must be >= {}, got {}", field, lower, r.min);
}

double width(const YamlNode& node, const char* key, double fallback) {
  const std::optional<YamlNode> child = node.find(key);
  if (!child) return fallback;
  const double x = child->as<double>();
  if (!(x >= 0.0)) child->fail_here("must be >= 0, got {}", x);
  return x;
}

UniformRange range(const YamlNode& node) {
  node.expect_only_keys({"min", "max"});
  UniformRange r{node.get<double>("min"), node.get<double>("max")};
  if (r.min > r.max) node.fail_here("min {} is above max {}", r.min, r.max);
  return r;
}

std::string vec(const Vec3& v) {
  std::ostringstream out;
  out.precision(9);
  out << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']';
  return out.str();
}

template <typename T> std::string list(const std::vector<T>& values) {
  std::ostringstream out;
  out.precision(9);
  out << '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out << ", ";
    if constexpr (std::is_same_v<T, Vec3>) {
      out << vec(values[i]);
    } else {
      out << values[i];
    }
  }
  out << ']';
  return out.str();
}

}  // namespace

void validate(const PerturbationRanges& r) {
  check_width(r.total_mass, "total_mass", 0.9);
  check_width(r.link_mass, "link_mass", 0.9);
  check_width(r.link_inertia, "link_inertia", 0.9);
  check_width(r.com_offset, "com_offset", 0.1);
  check_width(r.armature, "armature", 1.0);
  check_width(r.ground_height, "ground_height", 1.0);
  ensure(std::isfinite(r.sensor_noise) && r.sensor_noise >= 0.0 && r.sensor_noise <= 100.0,
         "perturbation: sensor_noise must be in [0, 100], got {}", r.sensor_noise);
  if (r.friction_set) check_range(r.friction, "friction", 0.0);
  check_range(r.torque_limit, "torque_limit", 1e-3);
  ensure(r.torque_limit.max <= 1.5, "perturbation: torque_limit.max must be <= 1.5, got {}",
         r.torque_limit.max);
  check_range(r.push_impulse, "push.impulse", 0.0);
  check_range(r.push_time, "push.time", 0.0);
  check_range(r.latency, "latency", 0.0);
  ensure(r.latency.max <= 0.1, "perturbation: latency.max must be <= 0.1 s, got {}", r.latency.max);
}

PerturbationRanges parse_perturbation_ranges(const YamlNode& node) {
  node.expect_only_keys({"total_mass", "link_mass", "link_inertia", "com_offset", "friction",
                         "torque_limit", "armature", "ground_height", "push", "latency",
                         "sensor_noise"});
  PerturbationRanges r;
  r.total_mass = width(node, "total_mass", r.total_mass);
  r.link_mass = width(node, "link_mass", r.link_mass);
  r.link_inertia = width(node, "link_inertia", r.link_inertia);
  r.com_offset = width(node, "com_offset", r.com_offset);
  r.armature = width(node, "armature", r.armature);
  r.ground_height = width(node, "ground_height", r.ground_height);
  r.sensor_noise = width(node, "sensor_noise", r.sensor_noise);
  if (const auto f = node.find("friction")) {
    r.friction = range(*f);
    r.friction_set = true;
  }
  if (const auto t = node.find("torque_limit")) r.torque_limit = range(*t);
  if (const auto l = node.find("latency")) r.latency = range(*l);
  if (const auto push = node.find("push")) {
    push->expect_only_keys({"impulse", "time"});
    r.push_impulse = range((*push)["impulse"]);
    r.push_time = range((*push)["time"]);
  }
  try {
    validate(r);
  } catch (const Error& e) {
    node.fail_here("{}", e.what());
  }
  return r;
}

PerturbationRanges load_perturbation_ranges(const std::string& path) {
  return parse_perturbation_ranges(YamlNode::load_file(path));
}

std::string to_json(const Perturbation& p) {
  std::ostringstream out;
  out.precision(9);
  out << "{\"seed\": " << p.seed << ", \"total_mass_scale\": " << p.total_mass_scale
      << ", \"mass_scale\": " << list(p.mass_scale)
      << ", \"inertia_scale\": " << list(p.inertia_scale)
      << ", \"com_offset\": " << list(p.com_offset) << ", \"friction\": " << p.friction
      << ", \"friction_drawn\": " << (p.friction_set ? "true" : "false")
      << ", \"torque_limit_scale\": " << p.torque_limit_scale
      << ", \"armature_scale\": " << list(p.armature_scale)
      << ", \"ground_height\": " << p.ground_height << ", \"push_impulse\": " << vec(p.push_impulse)
      << ", \"push_time\": " << p.push_time << ", \"latency\": " << p.latency
      << ", \"sensor_noise\": " << p.sensor_noise << "}";
  return out.str();
}

}  // namespace mato::sim
