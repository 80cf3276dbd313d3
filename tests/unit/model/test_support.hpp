#pragma once
// Shared fixtures for the mato::model tests: the shipped robots, a small test tree, random
// states and finite-difference helpers that use only forward kinematics and integrate().
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>

#include "mato/core/error.hpp"
#include "mato/model/algorithms.hpp"
#include "mato/model/data.hpp"
#include "mato/model/urdf_loader.hpp"

namespace mato::model::test {

inline std::string deploy_path(const std::string& relative) {
  return std::string(MATO_DEPLOY_DIR) + "/" + relative;
}
inline std::string data_path(const std::string& relative) {
  return std::string(MATO_MODEL_TEST_DATA) + "/" + relative;
}

inline const Robot& mini_cheetah() {
  static const Robot robot = load_robot(deploy_path("robots/mini_cheetah.yaml"));
  return robot;
}
inline const Robot& a1() {
  static const Robot robot = load_robot(deploy_path("robots/a1.yaml"));
  return robot;
}
inline const Model& tree() {
  static const Model model = build_model(data_path("tree.urdf"));
  return model;
}

// The models every algorithm test runs on.
inline const Model& model_named(const std::string& name) {
  if (name == "mini_cheetah") return mini_cheetah().model;
  if (name == "a1") return a1().model;
  return tree();
}
inline const std::vector<std::string> kModelNames = {"mini_cheetah", "a1", "tree"};

inline VecX random_vector(std::mt19937& rng, int n, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VecX x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

inline std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "<no mato::Error thrown>";
}

// World rotation vector taking R0 to R1 (R1 = exp(w) R0).
inline Vec3 rotation_difference(const Mat3& r1, const Mat3& r0) {
  const Eigen::AngleAxisd aa(r1 * r0.transpose());
  return aa.angle() * aa.axis();
}

// Central difference of a placement-valued function of t: [linear velocity; angular (world)].
inline Vec6 placement_rate(const std::function<SE3(double)>& placement, double eps = 1e-6) {
  const SE3 plus = placement(eps);
  const SE3 minus = placement(-eps);
  Vec6 out;
  out.head<3>() = (plus.translation - minus.translation) / (2 * eps);
  out.tail<3>() = rotation_difference(plus.rotation, minus.rotation) / (2 * eps);
  return out;
}

// Frame placement at integrate(q, v, t), by forward kinematics only.
inline SE3 frame_at(const Model& model, const VecX& q, const VecX& v, double t, FrameIndex frame) {
  Data data(model);
  forward_kinematics(model, data, integrate(model, q, v, t));
  return frame_placement(model, data, frame);
}

// Every frame of the model (links, fixed joints, joints).
inline std::vector<FrameIndex> test_frames(const Model& model) {
  std::vector<FrameIndex> frames;
  for (std::size_t k = 0; k < model.frames.size(); ++k)
    frames.push_back(static_cast<FrameIndex>(k));
  return frames;
}

}  // namespace mato::model::test
