#include "mato/control/config.hpp"

namespace mato::control {

const char* to_string(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::CentroidalMpc: return "centroidal_mpc";
    case ControllerKind::ConvexMpc: return "convex_mpc";
    case ControllerKind::JointPd: return "joint_pd";
  }
  return "unknown";
}

namespace {

template <std::size_t N>
void read_array(const YamlNode& node, const std::string& key, std::array<double, N>& out) {
  if (auto child = node.find(key)) {
    const std::vector<double> values = child->as_doubles(N);
    std::copy(values.begin(), values.end(), out.begin());
  }
}

void read_vec3(const YamlNode& node, const std::string& key, Vec3& out) {
  if (auto child = node.find(key)) {
    const std::vector<double> values = child->as_doubles(3);
    out = Vec3(values[0], values[1], values[2]);
  }
}

template <typename T> void read(const YamlNode& node, const std::string& key, T& out) {
  if (auto child = node.find(key)) out = child->as<T>();
}

void read_positive(const YamlNode& node, const std::string& key, double& out) {
  if (auto child = node.find(key)) {
    out = child->as<double>();
    if (!(out > 0.0)) child->fail_here("must be > 0, got {}", out);
  }
}

void read_gains(const YamlNode& node, const std::string& key, JointGains& gains) {
  auto child = node.find(key);
  if (!child) return;
  child->expect_only_keys({"kp", "kd"});
  read_array(*child, "kp", gains.kp);
  read_array(*child, "kd", gains.kd);
  for (std::size_t k = 0; k < kJointsPerLeg; ++k) {
    if (gains.kp[k] < 0 || gains.kd[k] < 0) child->fail_here("gains must be >= 0");
  }
}

void read_centroidal(const YamlNode& node, CentroidalMpcControllerSettings& s) {
  node.expect_only_keys({"horizon", "time_step", "solve_period", "weights", "friction",
                         "normal_force", "max_joint_acceleration", "joint_targets", "stance_gains",
                         "swing_gains"});
  if (auto jt = node.find("joint_targets")) {
    const std::string v = jt->as<std::string>();
    if (v == "plan") {
      s.joint_targets = JointTargets::Plan;
    } else if (v == "prediction") {
      s.joint_targets = JointTargets::Prediction;
    } else {
      jt->fail_here("expected 'plan' or 'prediction', got '{}'", v);
    }
  }
  if (auto h = node.find("horizon")) {
    s.mpc.horizon = h->as<int>();
    if (s.mpc.horizon < 1 || s.mpc.horizon > 100)
      h->fail_here("must be in 1..100, got {}", s.mpc.horizon);
  }
  read_positive(node, "time_step", s.mpc.time_step);
  read_positive(node, "solve_period", s.solve_period);
  if (auto w = node.find("weights")) {
    w->expect_only_keys({"linear_momentum", "angular_momentum", "position", "orientation",
                         "joint_position", "joint_velocity", "force", "joint_acceleration"});
    read_vec3(*w, "linear_momentum", s.mpc.linear_momentum_weight);
    read_vec3(*w, "angular_momentum", s.mpc.angular_momentum_weight);
    read_vec3(*w, "position", s.mpc.position_weight);
    read_vec3(*w, "orientation", s.mpc.orientation_weight);
    read_array(*w, "joint_position", s.mpc.joint_position_weight);
    read_array(*w, "joint_velocity", s.mpc.joint_velocity_weight);
    read_positive(*w, "force", s.mpc.force_weight);
    read_positive(*w, "joint_acceleration", s.mpc.joint_acceleration_weight);
  }
  read_positive(node, "friction", s.mpc.friction);
  if (auto f = node.find("normal_force")) {
    const std::vector<double> v = f->as_doubles(2);
    if (!(v[0] >= 0 && v[1] > v[0])) f->fail_here("expected [min, max] with 0 <= min < max");
    s.mpc.min_normal_force = v[0];
    s.mpc.max_normal_force = v[1];
  }
  read_positive(node, "max_joint_acceleration", s.mpc.max_joint_acceleration);
  read_gains(node, "stance_gains", s.stance_gains);
  read_gains(node, "swing_gains", s.swing_gains);
}

void read_convex(const YamlNode& node, ConvexMpcControllerSettings& s) {
  node.expect_only_keys({"horizon", "time_step", "solve_period", "mass", "inertia", "weights",
                         "alpha", "friction", "max_normal_force", "swing", "joint_gains"});
  if (auto h = node.find("horizon")) {
    s.mpc.horizon = h->as<int>();
    if (s.mpc.horizon < 1 || s.mpc.horizon > 100)
      h->fail_here("must be in 1..100, got {}", s.mpc.horizon);
  }
  read_positive(node, "time_step", s.mpc.time_step);
  read_positive(node, "solve_period", s.solve_period);
  read_positive(node, "mass", s.mpc.mass);
  read_vec3(node, "inertia", s.mpc.inertia);
  read_array(node, "weights", s.mpc.weights);
  read_positive(node, "alpha", s.mpc.alpha);
  read_positive(node, "friction", s.mpc.friction);
  read_positive(node, "max_normal_force", s.mpc.max_normal_force);
  if (auto sw = node.find("swing")) {
    sw->expect_only_keys({"kp", "kd"});
    read_vec3(*sw, "kp", s.swing.kp);
    read_vec3(*sw, "kd", s.swing.kd);
  }
  read_gains(node, "joint_gains", s.joint_gains);
}

}  // namespace

ControlConfig default_control_config(const model::RobotConfig& robot) {
  ControlConfig c;
  const JointGains robot_gains{robot.kp, robot.kd};
  c.centroidal_mpc.swing_gains = robot_gains;
  c.joint_pd.gains = robot_gains;
  c.supervisor.stand_gains = robot_gains;
  return c;
}

ControlConfig parse_control_config(const YamlNode& node, const model::RobotConfig& robot) {
  ControlConfig c = default_control_config(robot);
  node.expect_only_keys(
      {"controller", "centroidal_mpc", "convex_mpc", "joint_pd", "touchdown", "supervisor"});
  if (auto k = node.find("controller")) {
    const std::string kind = k->as<std::string>();
    if (kind == "centroidal_mpc") {
      c.kind = ControllerKind::CentroidalMpc;
    } else if (kind == "convex_mpc") {
      c.kind = ControllerKind::ConvexMpc;
    } else if (kind == "joint_pd") {
      c.kind = ControllerKind::JointPd;
    } else {
      k->fail_here("unknown controller '{}' (known: centroidal_mpc, convex_mpc, joint_pd)", kind);
    }
  }
  if (auto n = node.find("centroidal_mpc")) read_centroidal(*n, c.centroidal_mpc);
  if (auto n = node.find("convex_mpc")) read_convex(*n, c.convex_mpc);
  if (auto n = node.find("joint_pd")) {
    n->expect_only_keys({"gains", "feedforward"});
    read_gains(*n, "gains", c.joint_pd.gains);
    read(*n, "feedforward", c.joint_pd.feedforward);
  }
  if (auto n = node.find("touchdown")) {
    n->expect_only_keys(
        {"enabled", "knee_velocity_jump", "window", "blanking", "use_contact_sensing"});
    read(*n, "enabled", c.touchdown.enabled);
    read_positive(*n, "knee_velocity_jump", c.touchdown.knee_velocity_jump);
    read_positive(*n, "window", c.touchdown.window);
    read(*n, "blanking", c.touchdown.blanking);
    read(*n, "use_contact_sensing", c.touchdown.use_contact_sensing);
  }
  if (auto n = node.find("supervisor")) {
    n->expect_only_keys({"state_timeout", "hold_time", "ramp_time", "settle_time", "auto_start",
                         "hold_after_end", "damping_kd", "stand_gains", "moving_start_speed",
                         "flying_start", "flying_start_distance", "flying_start_speed",
                         "start_max_tilt", "start_max_distance"});
    read_positive(*n, "state_timeout", c.supervisor.state_timeout);
    read(*n, "hold_time", c.supervisor.hold_time);
    read_positive(*n, "ramp_time", c.supervisor.ramp_time);
    read(*n, "settle_time", c.supervisor.settle_time);
    read(*n, "auto_start", c.supervisor.auto_start);
    read(*n, "hold_after_end", c.supervisor.hold_after_end);
    read(*n, "damping_kd", c.supervisor.damping_kd);
    read_gains(*n, "stand_gains", c.supervisor.stand_gains);
    read_positive(*n, "moving_start_speed", c.supervisor.moving_start_speed);
    read(*n, "flying_start", c.supervisor.flying_start);
    read_positive(*n, "flying_start_distance", c.supervisor.flying_start_distance);
    read_positive(*n, "flying_start_speed", c.supervisor.flying_start_speed);
    read_positive(*n, "start_max_tilt", c.supervisor.start_max_tilt);
    read_positive(*n, "start_max_distance", c.supervisor.start_max_distance);
  }
  return c;
}

ControlConfig load_control_config(const std::string& path, const model::RobotConfig& robot) {
  return parse_control_config(YamlNode::load_file(path), robot);
}

std::unique_ptr<Controller> make_controller(const model::Robot& robot,
                                            const ControlConfig& config) {
  switch (config.kind) {
    case ControllerKind::CentroidalMpc:
      return std::make_unique<CentroidalMpcController>(robot, config.centroidal_mpc,
                                                       config.touchdown);
    case ControllerKind::ConvexMpc:
      return std::make_unique<ConvexMpcController>(robot, config.convex_mpc, config.touchdown);
    case ControllerKind::JointPd:
      return std::make_unique<JointPdController>(robot, config.joint_pd, config.touchdown);
  }
  fail("unknown controller kind");
}

}  // namespace mato::control
