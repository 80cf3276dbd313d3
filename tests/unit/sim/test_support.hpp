#pragma once
// Shared fixtures of the sim tests: the shipped robots, worlds on simple terrains, states.
#include <random>
#include <string>

#include "mato/model/algorithms.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/terrain.hpp"
#include "mato/sim/world.hpp"

namespace mato::sim::test {

inline std::string robot_yaml(const std::string& robot) {
  return std::string(MATO_DEPLOY_DIR) + "/robots/" + robot + ".yaml";
}

// Loaded once per robot per test binary (the loader is pure; this only saves time).
inline const model::Robot& robot(const std::string& name) {
  static const model::Robot mini_cheetah = model::load_robot(robot_yaml("mini_cheetah"));
  static const model::Robot a1 = model::load_robot(robot_yaml("a1"));
  if (name == "a1") return a1;
  return mini_cheetah;
}

// No joint friction / damping: the conservative system the physics checks need.
inline SimConfig ideal_config(const Vec3& gravity = Vec3(0, 0, -9.81)) {
  SimConfig config;
  config.gravity = gravity;
  config.joint_friction = false;
  return config;
}

// The YAML standing pose at base height z (feet on z = 0 when z = standing height).
inline VecX standing_q(const model::Robot& r, double z) {
  VecX q = model::neutral(r.model);
  q[2] = z;
  const std::vector<std::string> order = r.config.joint_order();
  for (int j = 0; j < kNumJoints; ++j)
    q[r.model.idx_q[r.model.body_of_joint(order[static_cast<std::size_t>(j)])]] =
        r.config.standing_joints[static_cast<std::size_t>(j)];
  return q;
}

// Joint positions strictly inside the hard stops and away from them by `margin`, base anywhere.
inline VecX random_q(const model::Robot& r, std::mt19937& rng, double margin = 0.2) {
  VecX q = model::random_configuration(r.model, rng, 1.0);
  for (int i = 1; i < r.model.nbodies; ++i) {
    const int iq = r.model.idx_q[i];
    const double lo = r.model.lower_position_limit[iq] + margin;
    const double hi = r.model.upper_position_limit[iq] - margin;
    q[iq] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

inline VecX random_v(const model::Robot& r, std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VecX v(r.model.nv);
  for (Eigen::Index k = 0; k < v.size(); ++k) v[k] = u(rng);
  return v;
}

inline VecX standing_gains(const model::Robot& r, bool kd) {
  VecX g(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j)
    g[j] = kd ? r.config.kd[static_cast<std::size_t>(j % 3)]
              : r.config.kp[static_cast<std::size_t>(j % 3)];
  return g;
}

}  // namespace mato::sim::test
