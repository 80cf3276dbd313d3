#pragma once
// Shared helpers of the centroidal tests: the shipped robots and motions, and physics checks
// written against the trajectory alone (no NLP code), so that they can catch NLP bugs.
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "mato/centroidal/centroidal.hpp"
#include "mato/core/error.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec_yaml.hpp"

namespace mato::centroidal::test {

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

inline CentroidalProblem problem(const motion::MotionSpec& s) {
  return make_problem(s, robot(s.robot));
}
inline CentroidalProblem problem(const std::string& motion) { return problem(spec(motion)); }

// The same motion on a coarser knot grid (its schedule must lie on that grid).
inline CentroidalProblem coarse_problem(const std::string& motion, double time_step) {
  motion::MotionSpec s = spec(motion);
  s.options.time_step = time_step;
  s.contacts = motion::ContactSchedule(s.contacts.stance(), s.duration, time_step);
  return problem(s);
}

// Test budgets: bounded and silent.
inline CentroidalOptions test_options() {
  CentroidalOptions options;
  options.solver.max_iterations = 400;
  options.solver.max_cpu_time = 120.0;
  options.solver.max_wall_time = 240.0;
  return options;
}

inline std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Sum of the contact forces and of their moments about the CoM, computed here from the
// trajectory (not by the NLP).
inline Vec3 total_force(const CentroidalKnot& k) { return k.forces.rowwise().sum(); }
inline Vec3 total_moment(const CentroidalKnot& k) {
  Vec3 moment = Vec3::Zero();
  for (int j = 0; j < kNumLegs; ++j) moment += (k.feet.col(j) - k.com).cross(k.forces.col(j));
  return moment;
}

// Newton-Euler (eq. 2) in trapezoidal form between consecutive knots, the friction pyramid on
// the terrain normal, zero swing forces, and stance feet fixed on the terrain. `tolerance`
// applies to the momentum balance in kg m/s and kg m^2/s.
inline void expect_physical(const CentroidalTrajectory& t, const CentroidalProblem& p,
                            double tolerance = 1e-5) {
  const double dt = p.time_step;
  const double m = t.mass;
  const double mu = p.spec.options.friction;
  double worst_linear = 0.0, worst_angular = 0.0, worst_pyramid = 0.0, worst_swing = 0.0,
         worst_slip = 0.0, worst_height = 0.0;
  for (std::size_t k = 0; k < t.knots.size(); ++k) {
    const CentroidalKnot& a = t.knots[k];
    for (int j = 0; j < kNumLegs; ++j) {
      const Vec3 f = a.forces.col(j);
      const Vec3 foot = a.feet.col(j);
      if (!a.contacts[static_cast<std::size_t>(j)]) {
        worst_swing = std::max(worst_swing, f.norm());
        continue;
      }
      const motion::TerrainPoint ground = p.spec.terrain.at(foot.x(), foot.y());
      EXPECT_TRUE(ground.supported) << "stance foot " << j << " unsupported at knot " << k;
      worst_height = std::max(worst_height, std::abs(foot.z() - ground.height));
      const Vec3& n = ground.normal;
      const double normal = f.dot(n);
      // The pyramid's faces (docs/centroidal.md): |f.t_i| <= mu f.n along t1 = the world x
      // axis projected on the surface and t2 = n x t1.
      const Vec3 t1 = (Vec3::UnitX() - n.x() * n).normalized();
      const Vec3 t2 = n.cross(t1);
      worst_pyramid = std::max({worst_pyramid, -normal, std::abs(f.dot(t1)) - mu * normal,
                                std::abs(f.dot(t2)) - mu * normal});
      if (k + 1 < t.knots.size() && t.knots[k + 1].contacts[static_cast<std::size_t>(j)])
        worst_slip = std::max(worst_slip, (t.knots[k + 1].feet.col(j) - foot).head<2>().norm());
    }
    if (k + 1 == t.knots.size()) continue;
    const CentroidalKnot& b = t.knots[k + 1];
    const Vec3 dk = m * (b.com_velocity - a.com_velocity);
    const Vec3 impulse = 0.5 * dt * (total_force(a) + total_force(b)) + dt * m * p.spec.gravity;
    worst_linear = std::max(worst_linear, (dk - impulse).norm());
    const Vec3 dl = b.angular_momentum - a.angular_momentum;
    const Vec3 angular_impulse = 0.5 * dt * (total_moment(a) + total_moment(b));
    worst_angular = std::max(worst_angular, (dl - angular_impulse).norm());
    const Vec3 dr = b.com - a.com;
    worst_linear =
        std::max(worst_linear, m * (dr - 0.5 * dt * (a.com_velocity + b.com_velocity)).norm() / dt);
  }
  EXPECT_LT(worst_linear, tolerance) << "linear momentum balance";
  EXPECT_LT(worst_angular, tolerance) << "angular momentum balance";
  EXPECT_LT(worst_pyramid, 1e-6) << "forces outside the friction pyramid";
  EXPECT_LT(worst_swing, 1e-9) << "swing forces";
  EXPECT_LT(worst_slip, 1e-6) << "stance feet slipping";
  EXPECT_LT(worst_height, 1e-6) << "stance feet off the terrain";
}

// The spec's targets, read back through the motion::Trajectory view (base pose from the CoM and
// the trunk orientation), at each target knot.
inline void expect_targets_met(const CentroidalTrajectory& t, const CentroidalProblem& p) {
  const motion::Trajectory view = to_motion_trajectory(t, p);
  for (const KnotTarget& target : p.targets) {
    const motion::TrajectoryKnot& w = view.knots[static_cast<std::size_t>(target.knot)];
    const CentroidalKnot& c = t.knots[static_cast<std::size_t>(target.knot)];
    const motion::Pose& pose = target.pose;
    SCOPED_TRACE("target knot " + std::to_string(target.knot));
    if (pose.rpy) {
      const Quat expected = motion::quaternion_from_rpy(*pose.rpy);
      EXPECT_LT(expected.angularDistance(w.orientation()), 1e-6);
    }
    // (The conversion puts the base with the standing joints' CoM offset.)
    if (pose.position && !pose.joints) {
      EXPECT_LT((w.q.head<3>() - *pose.position).norm(), 1e-6);
    }
    if (pose.linear_velocity) {
      EXPECT_LT((c.com_velocity - *pose.linear_velocity).norm(), 1e-6);
    }
    if (pose.angular_velocity) {
      EXPECT_LT((c.angular_velocity() - *pose.angular_velocity).norm(), 1e-6);
    }
    if (pose.feet) {
      EXPECT_LT((c.feet - *pose.feet).cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

// Solves a shipped motion and checks status, violation, physics and targets.
inline CentroidalResult solve_and_check(const std::string& motion,
                                        const CentroidalOptions& options) {
  const CentroidalProblem p = problem(motion);
  const CentroidalResult result = solve(p, options);
  const SolverStats& s = result.stats;
  std::printf(
      "%-24s %s, %d iterations, %.2f s wall, %.2f s CPU, violation %.1e, objective %.4f, %d vars, %d rows\n",
      motion.c_str(), to_string(s.status), s.iterations, s.solve_time, s.cpu_time,
      s.constraint_violation, s.objective, s.variables, s.constraints);
  EXPECT_EQ(s.status, SolveStatus::Success) << motion << ": " << s.reason;
  EXPECT_LE(s.constraint_violation, 1e-6) << motion;
  expect_physical(result.trajectory, p);
  expect_targets_met(result.trajectory, p);
  return result;
}

}  // namespace mato::centroidal::test
