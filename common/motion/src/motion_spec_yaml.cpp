#include "mato/motion/motion_spec_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "time_grid.hpp"

namespace mato::motion {

namespace {

namespace fs = std::filesystem;

// A foot in stance must sit on the terrain within this distance; a swing foot not below it.
constexpr double kFootTolerance = 0.005;  // m

// The size of a plan, bounded wherever a spec is read: local planning once ran a 60,001-knot
// spec until the machine's 4 GB cap. 1024 knots is what a Trajectory sample carries over DDS
// (the IDL's MAX_KNOTS), so every spec that loads can also be planned by mato-cen; 64
// iterations is what a PlanStatus reports and what `mato plan --iterations` offers.
constexpr int kMaxKnots = 1024;
constexpr int kMaxConsensusIterations = 64;

// Like YamlNode::expect_only_keys, but points at the offending entry's own line.
void reject_unknown_keys(const YamlNode& node, const std::vector<std::string>& allowed) {
  if (!node.is_map()) node.fail_here("expected a mapping");
  for (const std::string& key : node.keys()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    if (auto child = node.find(key))
      child->fail_here("unknown field '{}' (allowed: {})", key, list);
    node.expect_only_keys(allowed);  // the entry has no value to point at; name the mapping
  }
}

Vec3 read_vec3(const YamlNode& node) {
  const std::vector<double> v = node.as_doubles(3);
  return Vec3(v[0], v[1], v[2]);
}

double read_positive(const YamlNode& node) {
  const double value = node.as<double>();
  if (value <= 0.0) node.fail_here("must be positive, got {}", value);
  return value;
}

// [min, max] with min < max.
std::pair<double, double> read_range(const YamlNode& node) {
  const std::vector<double> v = node.as_doubles(2);
  if (!(v[0] < v[1]))
    node.fail_here("expected [min, max] with min < max, got [{}, {}]", v[0], v[1]);
  return {v[0], v[1]};
}

Rectangle read_area(const YamlNode& node) {
  const auto [x_min, x_max] = read_range(node["x"]);
  const auto [y_min, y_max] = read_range(node["y"]);
  return Rectangle{x_min, x_max, y_min, y_max};
}

bool is_robot_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

std::string read_robot(const YamlNode& node, const std::string& robots_dir) {
  const std::string robot = node.as<std::string>();
  const std::vector<std::string> known = known_robots(robots_dir);
  std::string list;
  for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
  if (list.empty()) list = "none";
  if (!is_robot_name(robot) || std::find(known.begin(), known.end(), robot) == known.end()) {
    node.fail_here("unknown robot '{}': no {}.yaml in robots directory '{}' (known robots: {})",
                   robot, robot, robots_dir, list);
  }
  return robot;
}

WholeBodyTracking read_wholebody_tracking(const YamlNode& node) {
  std::vector<std::string> names;
  for (int i = 0; i < kNumTrackingTerms; ++i)
    names.emplace_back(tracking_term_name(TrackingTerm(i)));
  reject_unknown_keys(node, names);
  WholeBodyTracking tracking;
  for (int i = 0; i < kNumTrackingTerms; ++i) {
    if (auto n = node.find(names[static_cast<std::size_t>(i)])) {
      const double weight = n->as<double>();
      if (!(weight >= 0.0) || !std::isfinite(weight))
        n->fail_here("must be a finite weight >= 0, got {}", weight);
      tracking.weights[static_cast<std::size_t>(i)] = weight;
    }
  }
  return tracking;
}

MotionOptions read_options(const std::optional<YamlNode>& node) {
  MotionOptions options;
  if (!node) return options;
  reject_unknown_keys(*node, {"ellipsoid", "time_step", "friction", "consensus_iterations",
                              "kinematic_box", "max_normal_force", "force_rate", "swing_clearance",
                              "wholebody_tracking", "first_iteration_tracking"});
  options.ellipsoid = node->get_or<bool>("ellipsoid", options.ellipsoid);
  if (auto n = node->find("time_step")) options.time_step = read_positive(*n);
  if (auto n = node->find("friction")) options.friction = read_positive(*n);
  if (auto n = node->find("consensus_iterations")) {
    options.consensus_iterations = n->as<int>();
    if (options.consensus_iterations < 1 || options.consensus_iterations > kMaxConsensusIterations)
      n->fail_here("must be in 1..{}, got {}", kMaxConsensusIterations,
                   options.consensus_iterations);
  }
  if (auto n = node->find("kinematic_box")) {
    const Vec3 box = read_vec3(*n);
    if (!(box.array() > 0.0).all())
      n->fail_here("half extents must be positive, got [{}, {}, {}]", box.x(), box.y(), box.z());
    options.kinematic_box = box;
  }
  if (auto n = node->find("max_normal_force")) options.max_normal_force = read_positive(*n);
  if (auto n = node->find("force_rate")) {
    const double rate = n->as<double>();
    if (!std::isfinite(rate) || rate < 0.0)
      n->fail_here("must be a finite rate >= 0 N/s (0: none), got {}", rate);
    options.force_rate = rate;
  }
  if (auto n = node->find("swing_clearance")) {
    const double clearance = n->as<double>();
    if (!std::isfinite(clearance) || clearance < 0.0 || clearance > 0.2)
      n->fail_here("must be a length in [0, 0.2] m, got {}", clearance);
    options.swing_clearance = clearance;
  }
  if (auto n = node->find("wholebody_tracking"))
    options.wholebody_tracking = read_wholebody_tracking(*n);
  if (auto n = node->find("first_iteration_tracking"))
    options.first_iteration_tracking = read_wholebody_tracking(*n);
  return options;
}

Terrain read_terrain(const std::optional<YamlNode>& node) {
  Terrain terrain;
  if (!node) return terrain;
  reject_unknown_keys(*node, {"ground", "ground_height", "boxes", "inclines", "gaps"});
  terrain.has_ground = node->get_or<bool>("ground", true);
  terrain.ground_height = node->get_or<double>("ground_height", 0.0);
  if (auto boxes = node->find("boxes")) {
    for (const YamlNode& b : boxes->elements()) {
      reject_unknown_keys(b, {"x", "y", "height"});
      terrain.boxes.push_back(TerrainBox{read_area(b), b.get<double>("height")});
    }
  }
  if (auto inclines = node->find("inclines")) {
    for (const YamlNode& n : inclines->elements()) {
      reject_unknown_keys(n, {"x", "y", "origin", "angle", "heading"});
      TerrainIncline incline;
      incline.area = read_area(n);
      incline.origin = read_vec3(n["origin"]);
      incline.angle = n.get<double>("angle");
      if (std::abs(incline.angle) >= 0.5 * std::numbers::pi) {
        n["angle"].fail_here("slope angle must be in (-pi/2, pi/2) rad, got {}", incline.angle);
      }
      incline.heading = n.get_or<double>("heading", 0.0);
      terrain.inclines.push_back(incline);
    }
  }
  if (auto gaps = node->find("gaps")) {
    for (const YamlNode& g : gaps->elements()) {
      reject_unknown_keys(g, {"x", "y"});
      terrain.gaps.push_back(TerrainGap{read_area(g)});
    }
  }
  return terrain;
}

ContactSchedule read_contacts(const YamlNode& node, double duration, double time_step) {
  std::vector<std::string> names(kLegNames.begin(), kLegNames.end());
  reject_unknown_keys(node, names);
  std::array<std::vector<Interval>, kNumLegs> stance;
  std::array<std::vector<YamlNode>, kNumLegs> nodes;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const YamlNode list = node[std::string(leg_name(leg))];
    if (!list.is_sequence())
      list.fail_here("expected a list of stance intervals [start, end] (s); [] for none");
    for (const YamlNode& element : list.elements()) {
      const std::vector<double> pair = element.as_doubles(2);
      stance[static_cast<std::size_t>(leg)].push_back(Interval{pair[0], pair[1]});
      nodes[static_cast<std::size_t>(leg)].push_back(element);
    }
  }
  if (auto issue = find_schedule_issue(stance, duration, time_step)) {
    nodes[static_cast<std::size_t>(issue->leg)][static_cast<std::size_t>(issue->interval)]
        .fail_here("{}", issue->message);
  }
  return ContactSchedule(std::move(stance), duration, time_step);
}

const std::vector<std::string> kPoseKeys = {"position",         "rpy",    "linear_velocity",
                                            "angular_velocity", "joints", "feet"};

Pose read_pose(const YamlNode& node) {
  Pose pose;
  if (auto n = node.find("position")) pose.position = read_vec3(*n);
  if (auto n = node.find("rpy")) pose.rpy = read_vec3(*n);
  if (auto n = node.find("linear_velocity")) pose.linear_velocity = read_vec3(*n);
  if (auto n = node.find("angular_velocity")) pose.angular_velocity = read_vec3(*n);
  if (auto n = node.find("joints")) {
    const std::vector<double> q = n->as_doubles(kNumJoints);
    pose.joints = Eigen::Map<const JointVector>(q.data());
  }
  if (auto n = node.find("feet")) {
    std::vector<std::string> names(kLegNames.begin(), kLegNames.end());
    reject_unknown_keys(*n, names);
    LegVectors feet;
    for (int leg = 0; leg < kNumLegs; ++leg)
      feet.col(leg) = read_vec3((*n)[std::string(leg_name(leg))]);
    pose.feet = feet;
  }
  return pose;
}

bool constrains_something(const Pose& p) {
  return p.position || p.rpy || p.linear_velocity || p.angular_velocity || p.joints || p.feet;
}

// Stance feet on the terrain, swing feet not inside it: a pose the robot can actually take.
void check_feet_on_terrain(const YamlNode& pose_node, const Pose& pose, const MotionSpec& spec,
                           double t) {
  if (!pose.feet) return;
  const YamlNode feet = pose_node["feet"];
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 foot = pose.feet->col(leg);
    const TerrainPoint ground = spec.terrain.at(foot.x(), foot.y());
    const bool stance = spec.contacts.in_contact(leg, t);
    const YamlNode where = feet[std::string(leg_name(leg))];
    if (stance && !ground.supported) {
      where.fail_here(
          "leg {} is in stance at t = {} s but the terrain gives no support at (x, y) = ({}, {})",
          leg_name(leg), t, foot.x(), foot.y());
    }
    if (stance && std::abs(foot.z() - ground.height) > kFootTolerance) {
      where.fail_here(
          "leg {} is in stance at t = {} s, so its foot must be on the terrain: z = {} m but the "
          "terrain height at ({}, {}) is {} m",
          leg_name(leg), t, foot.z(), foot.x(), foot.y(), ground.height);
    }
    if (!stance && ground.supported && foot.z() < ground.height - kFootTolerance) {
      where.fail_here(
          "leg {} is in swing at t = {} s but its foot is below the terrain: z = {} m, terrain {} m",
          leg_name(leg), t, foot.z(), ground.height);
    }
  }
}

// A time on the knot grid strictly inside the horizon.
double read_waypoint_time(const YamlNode& node, const MotionSpec& spec) {
  const double t = node.as<double>();
  if (!(t > 0.0 && t < spec.duration)) {
    node.fail_here("waypoint time {} s must lie strictly inside (0, duration = {} s)", t,
                   spec.duration);
  }
  if (!detail::on_grid(t, spec.options.time_step)) {
    node.fail_here("waypoint time {} s is not on the knot grid (a multiple of time_step {} s)", t,
                   spec.options.time_step);
  }
  return t;
}

}  // namespace

std::vector<std::string> known_robots(const std::string& robots_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(robots_dir, ec)) return out;
  for (const auto& entry : fs::directory_iterator(robots_dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      out.push_back(entry.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

MotionSpec parse_motion_spec(const YamlNode& root, const std::string& robots_dir,
                             const std::string& default_name) {
  reject_unknown_keys(root, {"name", "description", "robot", "duration", "contacts", "initial",
                             "final", "waypoints", "terrain", "gravity", "options"});
  MotionSpec spec;
  spec.name = root.get_or<std::string>("name", default_name);
  spec.description = root.get_or<std::string>("description", "");
  spec.robot = read_robot(root["robot"], robots_dir);
  spec.options = read_options(root.find("options"));

  const YamlNode duration = root["duration"];
  spec.duration = read_positive(duration);
  if (!detail::on_grid(spec.duration, spec.options.time_step)) {
    duration.fail_here(
        "duration {} s is not a whole number of time steps (options.time_step = {} s)",
        spec.duration, spec.options.time_step);
  }
  if (spec.knot_count() > kMaxKnots) {
    duration.fail_here("duration {} s at time_step {} s gives {} knots, at most {} are allowed",
                       spec.duration, spec.options.time_step, spec.knot_count(), kMaxKnots);
  }
  if (auto gravity = root.find("gravity")) {
    // Finite, and at most 100 m/s^2 (about 10 g): beyond any experiment with a legged robot,
    // and ODE aborts the simulator on a gravity of 1e300.
    spec.gravity = read_vec3(*gravity);
    if (!spec.gravity.allFinite())
      gravity->fail_here("must be finite, got [{}, {}, {}]", spec.gravity.x(), spec.gravity.y(),
                         spec.gravity.z());
    if (spec.gravity.norm() > 100.0)
      gravity->fail_here("magnitude {} m/s^2: must be at most 100 m/s^2", spec.gravity.norm());
  }
  spec.terrain = read_terrain(root.find("terrain"));
  spec.contacts = read_contacts(root["contacts"], spec.duration, spec.options.time_step);

  const YamlNode initial = root["initial"];
  reject_unknown_keys(initial, kPoseKeys);
  spec.initial = read_pose(initial);
  if (!spec.initial.position) initial["position"];  // fails naming the missing field
  if (!spec.initial.rpy) initial["rpy"];
  if (!spec.initial.linear_velocity) spec.initial.linear_velocity = Vec3::Zero();
  if (!spec.initial.angular_velocity) spec.initial.angular_velocity = Vec3::Zero();
  check_feet_on_terrain(initial, spec.initial, spec, 0.0);

  const YamlNode final_node = root["final"];
  reject_unknown_keys(final_node, kPoseKeys);
  spec.final = read_pose(final_node);
  if (!constrains_something(spec.final)) final_node.fail_here("the final pose constrains nothing");
  check_feet_on_terrain(final_node, spec.final, spec, spec.duration);

  if (auto waypoints = root.find("waypoints")) {
    for (const YamlNode& w : waypoints->elements()) {
      std::vector<std::string> keys = kPoseKeys;
      keys.push_back("time");
      reject_unknown_keys(w, keys);
      const YamlNode time = w["time"];
      Waypoint waypoint{read_waypoint_time(time, spec), read_pose(w)};
      if (!spec.waypoints.empty() &&
          waypoint.time <= spec.waypoints.back().time + detail::kTimeTolerance) {
        time.fail_here("waypoint times must increase: {} s follows {} s", waypoint.time,
                       spec.waypoints.back().time);
      }
      if (!constrains_something(waypoint.pose)) w.fail_here("the waypoint constrains nothing");
      check_feet_on_terrain(w, waypoint.pose, spec, waypoint.time);
      spec.waypoints.push_back(std::move(waypoint));
    }
  }
  return spec;
}

MotionSpec load_motion_spec(const std::string& path, const std::string& robots_dir) {
  const YamlNode root = YamlNode::load_file(path);
  if (!root.is_map())
    root.fail_here("a motion spec must be a mapping of fields (see docs/motion.md)");
  return parse_motion_spec(root, robots_dir, fs::path(path).stem().string());
}

}  // namespace mato::motion
