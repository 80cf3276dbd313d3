#pragma once
// Shared helpers of the whole-body tests: the Mini Cheetah, states near its stand, knot costs
// with every term active, and finite differences on the state manifold.
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "mato/model/configuration.hpp"
#include "mato/model/kinematics.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/wholebody/knot_cost.hpp"
#include "mato/wholebody/multibody_state.hpp"
#include "mato/wholebody/wholebody_actions.hpp"

namespace mato::wholebody::test {

inline const model::Robot& mini_cheetah() {
  static const model::Robot robot = model::load_robot(MATO_DEPLOY_DIR "/robots/mini_cheetah.yaml");
  return robot;
}

// The Mini Cheetah's model, shared by the knot costs, constraints and states of a test.
inline std::shared_ptr<const model::Model> shared_model() {
  static const auto m = std::make_shared<const model::Model>(mini_cheetah().model);
  return m;
}

inline VecX standing_configuration(const model::Robot& robot) {
  VecX q = model::neutral(robot.model);
  q[2] = robot.config.standing_base_height;
  for (int j = 0; j < kNumJoints; ++j) q[7 + j] = robot.config.standing_joints[j];
  return q;
}

// The stand perturbed: base tilted and shifted, joints moved, random velocities.
inline VecX random_state(const model::Robot& robot, std::mt19937& rng, double size = 0.2) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const model::Model& m = robot.model;
  VecX dq(m.nv);
  for (int i = 0; i < m.nv; ++i) dq[i] = size * u(rng);
  VecX x(m.nq + m.nv);
  x.head(m.nq) = model::integrate(m, standing_configuration(robot), dq, 1.0);
  for (int i = 0; i < m.nv; ++i) x[m.nq + i] = 5.0 * size * u(rng);
  return x;
}

// The stance feet of `contacts` at the robot's stand, each anchored where its foot is there plus
// `offset` (world).
inline StanceFeet stance_feet_at_stand(const model::Robot& robot,
                                       const motion::ContactSet& contacts,
                                       const Vec3& offset = Vec3::Zero()) {
  StanceFeet feet;
  model::Data data(robot.model);
  model::forward_kinematics(robot.model, data, standing_configuration(robot));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contacts[static_cast<std::size_t>(leg)]) continue;
    feet.legs.push_back(leg);
    feet.frames.push_back(robot.foot_frames[leg]);
    feet.anchors.push_back(
        model::frame_placement(robot.model, data, robot.foot_frames[leg]).translation + offset);
  }
  return feet;
}

// Knot cost settings with every term active: targets away from the state (forces too), a tight
// friction pyramid around a tilted normal, velocity and contact-force weights, torque limits.
inline KnotCostSettings busy_cost_settings(KnotKind kind, const motion::ContactSet& stance,
                                           std::mt19937& rng) {
  const model::Robot& robot = mini_cheetah();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  KnotCostSettings s;
  s.kind = kind;
  s.scale = kind == KnotKind::Running ? 0.01 : 1.0;
  s.stance = stance;
  s.friction = 0.05;
  for (auto& n : s.normals) n = Vec3(0.1, -0.05, 1.0).normalized();
  s.weights.base_linear_velocity = 1.0;
  s.weights.base_angular_velocity = 1.0;
  s.weights.torque_limits = 10.0;
  s.weights.contact_force = 1e-2;
  KnotTarget& t = s.target;
  t.com = Vec3(0.02, -0.01, 0.25);
  for (int i = 0; i < 6; ++i) t.momentum[i] = u(rng);
  for (int leg = 0; leg < kNumLegs; ++leg) t.feet.col(leg) = Vec3(u(rng), u(rng), 0.02);
  for (int leg = 0; leg < kNumLegs; ++leg)
    t.forces.col(leg) = 30.0 * Vec3(u(rng), u(rng), 1.0 + u(rng));
  t.posture = standing_configuration(robot);
  t.posture.segment<4>(3) = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())).coeffs();
  t.velocity = VecX::Constant(robot.model.nv, 0.1);
  return s;
}

// Central differences on the manifold: column i is [f(x (+) h e_i) (-) f(x (+) -h e_i)] / 2h,
// both measured from f(x). f maps a state to a point of `out_state`.
template <typename F>
MatX manifold_jacobian(const ocp::State& in_state, const ocp::State& out_state, const VecX& x,
                       F&& f, double h = 1e-6) {
  const VecX f0 = f(x);
  MatX J(out_state.ndx(), in_state.ndx());
  VecX dx = VecX::Zero(in_state.ndx());
  for (int i = 0; i < in_state.ndx(); ++i) {
    dx.setZero();
    dx[i] = h;
    const VecX up = out_state.difference(f0, f(in_state.integrate(x, dx)));
    dx[i] = -h;
    const VecX down = out_state.difference(f0, f(in_state.integrate(x, dx)));
    J.col(i) = (up - down) / (2.0 * h);
  }
  return J;
}

// Gradient of a scalar function along tangent directions of x.
template <typename F>
VecX manifold_gradient(const ocp::State& state, const VecX& x, F&& f, double h = 1e-6) {
  VecX g(state.ndx());
  VecX dx = VecX::Zero(state.ndx());
  for (int i = 0; i < state.ndx(); ++i) {
    dx.setZero();
    dx[i] = h;
    const double up = f(state.integrate(x, dx));
    dx[i] = -h;
    const double down = f(state.integrate(x, dx));
    g[i] = (up - down) / (2.0 * h);
  }
  return g;
}

template <typename F> MatX euclidean_jacobian(const VecX& u, F&& f, double h = 1e-6) {
  const VecX f0 = f(u);
  MatX J(f0.size(), u.size());
  VecX p = u;
  for (int i = 0; i < u.size(); ++i) {
    p[i] = u[i] + h;
    const VecX up = f(p);
    p[i] = u[i] - h;
    const VecX down = f(p);
    p[i] = u[i];
    J.col(i) = (up - down) / (2.0 * h);
  }
  return J;
}

// |a - b| relative to the size of b (at least 1).
inline double relative_error(const MatX& a, const MatX& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(1.0, b.lpNorm<Eigen::Infinity>());
}

}  // namespace mato::wholebody::test
