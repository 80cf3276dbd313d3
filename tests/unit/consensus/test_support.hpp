#pragma once
// Shared helpers of the consensus tests: the shipped robots and motions, bounded solver budgets.
#include <functional>
#include <map>
#include <string>

#include "mato/consensus/consensus.hpp"
#include "mato/core/error.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec_yaml.hpp"

namespace mato::consensus::test {

inline const std::string kDeploy = MATO_DEPLOY_DIR;

inline const model::Robot& robot(const std::string& name) {
  static std::map<std::string, model::Robot> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(name, model::load_robot(kDeploy + "/robots/" + name + ".yaml")).first;
  return it->second;
}

inline motion::MotionSpec spec(const std::string& motion) {
  return motion::load_motion_spec(kDeploy + "/motions/" + motion + ".yaml", kDeploy + "/robots");
}

// Bounded budgets so that a regression fails instead of hanging the suite.
inline ConsensusOptions options(ConsensusPolicy policy) {
  ConsensusOptions o;
  o.policy = policy;
  o.centroidal.solver.max_cpu_time = 120.0;
  o.centroidal.solver.max_wall_time = 240.0;
  return o;
}

inline std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

inline double yaw(const motion::TrajectoryKnot& knot) {
  const Mat3 r = knot.orientation().toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

}  // namespace mato::consensus::test
