// The momentum-conserving flight step (flight_step.hpp) against conservation laws and a fine
// RK4 reference of the continuous dynamics (rk4_reference.hpp), next to semi-implicit Euler.
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mato/model/center_of_mass.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/forward_dynamics.hpp"
#include "mato/wholebody/flight_step.hpp"
#include "rk4_reference.hpp"
#include "test_support.hpp"

namespace mato::wholebody {
namespace {

VecX torque_of(const VecX& u) {
  VecX tau = VecX::Zero(18);
  tau.tail(12) = u;
  return tau;
}

// One knot: the momentum-conserving step, or semi-implicit Euler (v' = v + dt a, q' = q (+) dt v').
VecX step(const model::Model& m, const VecX& x, const VecX& tau, double dt, bool conserving) {
  model::Data data(m);
  const VecX q = x.head(m.nq), v = x.tail(m.nv);
  const VecX a = model::forward_dynamics(m, data, q, v, tau);
  VecX out(m.nq + m.nv);
  if (conserving) {
    FlightStepData work(m);
    flight_step(m, work, q, v, a, dt, out);
  } else {
    out.tail(m.nv) = v + dt * a;
    out.head(m.nq) = model::integrate(m, q, VecX(out.tail(m.nv)), dt);
  }
  return out;
}

Vec6 momentum(const model::Model& m, const VecX& x) {
  model::Data data(m);
  return model::centroidal_momentum(m, data, x.head(m.nq), x.tail(m.nv));
}

TEST(FlightStep, MomentumFollowsGravityExactly) {
  const model::Model& m = test::mini_cheetah().model;  // gravity on
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Vec6 gravity_rate;
  gravity_rate << model::total_mass(m) * m.gravity, Vec3::Zero();
  for (int trial = 0; trial < 5; ++trial) {
    const VecX x = test::random_state(test::mini_cheetah(), rng, 0.3);
    VecX u(12);
    for (int j = 0; j < 12; ++j) u[j] = 15.0 * uni(rng);
    const VecX x1 = step(m, x, torque_of(u), 0.01, true);
    const Vec6 expected = momentum(m, x) + 0.01 * gravity_rate;
    EXPECT_LT((momentum(m, x1) - expected).norm(), 1e-10 * (1.0 + expected.norm()));
    // Euler's error, for scale: not round-off.
    const VecX xe = step(m, x, torque_of(u), 0.01, false);
    EXPECT_GT((momentum(m, xe) - expected).norm(), 1e-5);
  }
}

// Local error against RK4 (200 substeps) shrinks like dt^2: the step is consistent.
TEST(FlightStep, ConvergesToTheContinuousDynamics) {
  const model::Model& m = test::mini_cheetah().model;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const VecX x = test::random_state(test::mini_cheetah(), rng, 0.3);
  VecX u(12);
  for (int j = 0; j < 12; ++j) u[j] = 10.0 * uni(rng);
  double previous = 0.0;
  for (double dt : {0.004, 0.002, 0.001}) {
    const VecX exact = test::rk4_flight(m, x, torque_of(u), dt, 200);
    VecX d(m.nv);
    const VecX x1 = step(m, x, torque_of(u), dt, true);
    model::difference(m, exact.head(m.nq), x1.head(m.nq), d);
    const double error = d.norm() + (x1.tail(m.nv) - exact.tail(m.nv)).norm() * dt;
    std::cout << "dt " << dt << ": local error " << error << "\n";
    if (previous > 0.0) {
      EXPECT_GT(previous / error, 3.0);
    }
    previous = error;
  }
}

// The diagnosis of the zero-g reorientation: zero gravity, from rest, hips and knees driven by
// torques that flip sign every knot (bang-bang at the limits), for 1 s. Nothing can give the
// robot momentum, so its trunk can only turn as its joint path dictates. Reference: that joint
// path (linear between the knots) with the base moved by exact momentum conservation (RK4, 20
// substeps a knot). Euler gains momentum and turns the trunk by much more; the conserving step
// keeps h = 0 and follows the reference.
TEST(FlightStep, BangBangTorquesTurnTheTrunkOnlyAsTheJointPathAllows) {
  model::Model m = test::mini_cheetah().model;
  m.gravity.setZero();
  VecX x0 = VecX::Zero(m.nq + m.nv);
  x0.head(m.nq) = test::standing_configuration(test::mini_cheetah());
  const double dt = 0.01;
  const int knots = 100;
  struct Run {
    bool conserving;
    VecX x;
    std::vector<VecX> joints;
    double h_max = 0.0;
  };
  std::array<Run, 2> runs{Run{false, x0, {x0.segment(7, 12)}}, Run{true, x0, {x0.segment(7, 12)}}};
  for (int k = 0; k < knots; ++k) {
    VecX u = VecX::Zero(12);
    const double s = (k % 2 == 0) ? 1.0 : -1.0;
    for (int leg = 0; leg < 4; ++leg) {
      u[3 * leg + 0] = s * 17.0 * (leg % 2 == 0 ? 1.0 : -1.0);
      u[3 * leg + 1] = s * 17.0;
      u[3 * leg + 2] = -s * 25.0 * (leg < 2 ? 1.0 : -1.0);
    }
    for (Run& r : runs) {
      r.x = step(m, r.x, torque_of(u), dt, r.conserving);
      r.joints.push_back(r.x.segment(7, 12));
      r.h_max = std::max(r.h_max, momentum(m, r.x).norm());
    }
  }
  std::array<double, 2> error{}, turned{};
  for (int i = 0; i < 2; ++i) {
    const std::vector<VecX> ref =
        test::follow_joint_path(m, x0.head(m.nq), Vec6::Zero(), runs[i].joints, dt, 20);
    VecX d(m.nv);
    model::difference(m, ref.back(), runs[i].x.head(m.nq), d);
    error[i] = d.segment<3>(3).norm();
    model::difference(m, x0.head(m.nq), runs[i].x.head(m.nq), d);
    turned[i] = d.segment<3>(3).norm();
    std::cout << (runs[i].conserving ? "conserving" : "Euler") << ": |h| up to " << runs[i].h_max
              << ", trunk turned " << turned[i] << " rad, off the joint path's turn by " << error[i]
              << " rad\n";
  }
  EXPECT_GT(runs[0].h_max, 1e-2);
  EXPECT_LT(runs[1].h_max, 1e-10);
  EXPECT_GT(error[0], 0.1);              // Euler: a turn the joint path cannot give
  EXPECT_LT(error[1], 0.05 * error[0]);  // conserving: the joint path's own turn
}

}  // namespace
}  // namespace mato::wholebody
