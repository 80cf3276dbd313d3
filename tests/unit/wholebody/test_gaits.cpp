// The same solver on other motions: a trot (two-foot stances, five touchdowns) against a
// hand-built reference, and limb waving in zero gravity (flight only), where the dynamics must
// conserve the centroidal momentum whatever the torques.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "mato/model/algorithms.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/wholebody/wholebody_solver.hpp"
#include "test_support.hpp"

namespace mato::wholebody {
namespace {

motion::MotionSpec load_spec(const std::string& name) {
  return motion::load_motion_spec(MATO_DEPLOY_DIR "/motions/" + name + ".yaml",
                                  MATO_DEPLOY_DIR "/robots");
}

struct Stand {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  motion::LegVectors feet;
};

Stand stand_of(const model::Robot& robot, const motion::MotionSpec& spec) {
  model::Model m = robot.model;
  model::Data data(m);
  const VecX q0 = initial_state(robot, spec).head(m.nq);
  Stand s;
  s.mass = model::total_mass(m);
  s.com = model::center_of_mass(m, data, q0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    s.feet.col(leg) = model::frame_placement(m, data, robot.foot_frames[leg]).translation;
  }
  return s;
}

double smooth(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s *
         (10.0 - 15.0 * s + 6.0 * s * s);  // quintic: zero velocity and acceleration at the ends
}

// Trot reference: the CoM glides 0.4 m forward (quintic in time); each foot lands under its hip
// at the middle of its stance and swings in between on a 4 cm high arc.
CentroidalReference trot_reference(const model::Robot& robot, const motion::MotionSpec& spec) {
  const Stand s = stand_of(robot, spec);
  const double T = spec.duration;
  const double travel = spec.final.position->x() - spec.initial.position->x();
  auto com_x = [&](double t) { return s.com.x() + travel * smooth(t / T); };
  auto com_vx = [&](double t) {
    const double u = std::clamp(t / T, 0.0, 1.0);
    return travel / T * 30.0 * u * u * (1.0 - u) * (1.0 - u);
  };
  auto com_ax = [&](double t) {
    const double u = std::clamp(t / T, 0.0, 1.0);
    return travel / (T * T) * 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
  };
  // Foothold of each stance interval.
  auto foothold = [&](int leg, const motion::Interval& iv) {
    Vec3 p = s.feet.col(leg);
    p.x() += com_x(0.5 * (iv.start + iv.end)) - s.com.x();
    if (iv.start == 0.0) p.x() = s.feet(0, leg);  // the initial footholds are given
    return p;
  };
  CentroidalReference ref;
  for (int k = 0; k < spec.knot_count(); ++k) {
    const double t = spec.knot_time(k);
    CentroidalKnot knot;
    knot.time = t;
    knot.contacts = spec.contacts_at_knot(k);
    knot.com = Vec3(com_x(t), s.com.y(), s.com.z());
    knot.momentum << s.mass * com_vx(t), 0.0, 0.0, 0.0, 0.0, 0.0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto& stance = spec.contacts.stance(leg);
      for (std::size_t i = 0; i < stance.size(); ++i) {
        if (knot.contacts[leg] && t >= stance[i].start - 1e-12)
          knot.feet.col(leg) = foothold(leg, stance[i]);
        if (!knot.contacts[leg] && i + 1 < stance.size() && t >= stance[i].end - 1e-12 &&
            t < stance[i + 1].start) {
          const double u = (t - stance[i].end) / (stance[i + 1].start - stance[i].end);
          const Vec3 a = foothold(leg, stance[i]);
          const Vec3 b = foothold(leg, stance[i + 1]);
          knot.feet.col(leg) = a + smooth(u) * (b - a) + Vec3(0, 0, 0.04 * 4.0 * u * (1.0 - u));
        }
      }
    }
    const int n = motion::count(knot.contacts);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (knot.contacts[leg]) {
        knot.forces.col(leg) = s.mass * (Vec3(com_ax(t), 0, 0) - spec.gravity) / n;
      }
    }
    ref.knots.push_back(knot);
  }
  return ref;
}

TEST(Trot, ConvergesWithTwoFootStancesAndFiveTouchdowns) {
  const model::Robot& robot = test::mini_cheetah();
  const motion::MotionSpec spec = load_spec("trot");
  const CentroidalReference ref = trot_reference(robot, spec);
  ocp::ThreadPool pool(2);
  WholeBodyReport report;
  const WholeBodySolution sol = solve_wholebody(robot, spec, ref, {}, std::nullopt, &pool, &report);
  const ocp::SolveResult& r = sol.solver;
  std::cout << "trot: " << to_string(r.status) << " after " << r.iterations << " iterations, "
            << report.solve_seconds << " s, cost " << r.cost << "\n";
  for (const ocp::OuterIterationLog& o : sol.constraints.log) {
    std::cout << "  outer: " << o.fddp_iterations << " FDDP iterations, violation " << o.violation
              << ", penalty " << o.penalty << ", gaps after, anchors moved " << o.anchor_moved
              << " m\n";
  }
  for (const ocp::GroupViolation& g : sol.constraints.groups) {
    std::cout << "  " << g.name << " " << g.worst << " at node " << g.node << "\n";
  }
  // The last solve of the augmented-Lagrangian loop may stop at FDDP's acceptable level or on its
  // inner budget: a feasible iterate whose constraints hold is what must come out.
  EXPECT_NE(r.status, ocp::SolveStatus::NumericalFailure) << r.message;
  EXPECT_LT(r.gap_norm, 1e-8);
  EXPECT_TRUE(sol.constraints.satisfied) << "violation " << sol.constraints.violation;
  double com_error = 0.0;
  int touchdowns = 0;
  const model::Model& m = robot.model;
  model::Data data(m);
  MatX J(3, m.nv);
  for (std::size_t k = 0; k < sol.knots.size(); ++k) {
    com_error = std::max(com_error, (sol.knots[k].com - ref.knots[k].com).norm());
    if (!sol.knots[k].v_before_impact) continue;
    ++touchdowns;
    model::forward_kinematics(m, data, sol.knots[k].q);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!sol.knots[k].contacts[leg]) continue;
      model::frame_point_jacobian(m, data, robot.foot_frames[leg], J);
      EXPECT_LT((J * sol.knots[k].v).norm(), 1e-8);
    }
  }
  std::cout << "trot: max CoM error " << com_error << " m, final x " << sol.knots.back().q[0]
            << " m\n";
  EXPECT_EQ(touchdowns, 5);
  EXPECT_LT(com_error, 0.03);
  EXPECT_NEAR(sol.knots.back().com.x(), ref.knots.back().com.x(), 0.02);
}

// Zero gravity, no contacts: whatever the torques, the centroidal momentum cannot change,
// dh/dt = A(q) a + dA/dt v = 0 at every knot (a = (v_{k+1} - v_k) / dt is the forward dynamics'
// acceleration of the Euler step). The discrete h itself drifts by O(dt) (the Euler step does
// not preserve A(q) v exactly); that drift is printed.
TEST(ZeroGravity, LimbWavingConservesTheCentroidalMomentum) {
  const model::Robot& robot = test::mini_cheetah();
  motion::MotionSpec spec = load_spec("zero_g_reorientation");
  spec.final.rpy.reset();  // no 90 deg turn: that is the inertia-shaping problem CEN must lead
  const Stand s = stand_of(robot, spec);
  CentroidalReference ref;
  for (int k = 0; k < spec.knot_count(); ++k) {
    CentroidalKnot knot;
    knot.time = spec.knot_time(k);
    knot.contacts = spec.contacts_at_knot(k);
    knot.com = s.com;
    knot.feet = s.feet;
    for (int leg = 0; leg < kNumLegs; ++leg) {  // feet circle 4 cm in the sagittal plane
      const double phase = 2.0 * M_PI * knot.time + leg * M_PI / 2.0;
      knot.feet.col(leg) += 0.04 * Vec3(std::cos(phase), 0.0, std::sin(phase));
    }
    ref.knots.push_back(knot);
  }
  WholeBodyOptions options;
  options.fddp.max_iterations = 60;
  ocp::ThreadPool pool(2);
  const WholeBodySolution sol = solve_wholebody(robot, spec, ref, options, std::nullopt, &pool);
  const ocp::SolveResult& r = sol.solver;
  std::cout << "zero-g: " << to_string(r.status) << " after " << r.iterations << " iterations\n";
  EXPECT_EQ(r.status, ocp::SolveStatus::Converged) << r.message;
  EXPECT_EQ(sol.solver.xs.size(), 201u);  // flight only: no impulse node
  model::Model m = robot.model;
  m.gravity.setZero();
  model::Data data(m);
  // h = A(q) v recomputed from the knots (not the solution's own h): exactly conserved by the
  // momentum-conserving flight step, while the joints' share A_j vj is far from zero.
  double drift = 0.0, joint_share = 0.0, torque = 0.0;
  for (std::size_t k = 0; k < sol.knots.size(); ++k) {
    const VecX& q = sol.knots[k].q;
    const VecX& v = sol.knots[k].v;
    const MatX A = model::centroidal_momentum_matrix(m, data, q);
    drift = std::max(drift, (A * v).norm());
    joint_share = std::max(joint_share, (A.rightCols(12) * v.tail(12)).norm());
    if (k + 1 < sol.knots.size())
      torque = std::max(torque, sol.knots[k].tau.lpNorm<Eigen::Infinity>());
  }
  std::cout << "zero-g: max |h| " << drift << " (joints' share |A_j vj| up to " << joint_share
            << "), max |tau| " << torque << "\n";
  EXPECT_GT(torque, 0.05);               // the legs do work
  EXPECT_GT(joint_share, 1e-2);          // the momentum terms are not trivially zero
  EXPECT_LT(drift, 1e-9 * joint_share);  // and they cancel
}

}  // namespace
}  // namespace mato::wholebody
