// The linear prediction (10) over one horizon against the nonlinear full centroidal dynamics
// (8) integrated with common/model: A(q), the CoM and the feet at the actual configuration,
// RK4 with small steps, inputs held over each MPC step.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "mato/control/centroidal_mpc.hpp"
#include "mato/control/orientation.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

using namespace layout;

struct NonlinearState {
  ConfigVector q;
  Vec6 h;
  JointVector qd;
};

// d/dt of (q via nu, h, qd) under input u: returns (nu (18 = base twist + qd), dh, qdd).
struct Rate {
  VelocityVector v;
  Vec6 dh;
  JointVector qdd;
};

Rate rate(const model::Robot& robot, model::Data& data, const NonlinearState& s,
          const CentroidalInput& u) {
  Rate r;
  r.v.head<6>() = testing::base_velocity_for_momentum(robot, data, s.q, s.h, s.qd);
  r.v.tail<kNumJoints>() = s.qd;
  model::forward_kinematics(robot.model, data, s.q);
  const Vec3 com = model::center_of_mass(robot.model, data, s.q);
  r.dh.setZero();
  r.dh.head<3>() = model::total_mass(robot.model) * robot.model.gravity;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 f = u.segment<3>(3 * leg);
    const Vec3 p =
        model::frame_placement(robot.model, data, robot.foot_frames[static_cast<std::size_t>(leg)])
            .translation;
    r.dh.head<3>() += f;
    r.dh.tail<3>() += (p - com).cross(f);
  }
  r.qdd = u.segment<kNumJoints>(kJointAcceleration);
  return r;
}

NonlinearState advance(const model::Robot& robot, const NonlinearState& s, const Rate& r,
                       double h) {
  NonlinearState out;
  out.q = model::integrate(robot.model, s.q, r.v, h);
  out.h = s.h + h * r.dh;
  out.qd = s.qd + h * r.qdd;
  return out;
}

NonlinearState rk4(const model::Robot& robot, model::Data& data, const NonlinearState& s,
                   const CentroidalInput& u, double dt, int substeps) {
  NonlinearState x = s;
  const double h = dt / substeps;
  for (int i = 0; i < substeps; ++i) {
    const Rate k1 = rate(robot, data, x, u);
    const Rate k2 = rate(robot, data, advance(robot, x, k1, h / 2), u);
    const Rate k3 = rate(robot, data, advance(robot, x, k2, h / 2), u);
    const Rate k4 = rate(robot, data, advance(robot, x, k3, h), u);
    Rate avg;
    avg.v = (k1.v + 2 * k2.v + 2 * k3.v + k4.v) / 6;
    avg.dh = (k1.dh + 2 * k2.dh + 2 * k3.dh + k4.dh) / 6;
    avg.qdd = (k1.qdd + 2 * k2.qdd + 2 * k3.qdd + k4.qdd) / 6;
    x = advance(robot, x, avg, h);
  }
  return x;
}

struct Errors {
  double momentum = 0, position = 0, orientation = 0, joints = 0, joint_rates = 0;
};

// Largest prediction errors over the horizon, and in `travel` how far the nonlinear motion
// went from the initial state in the same time (what the errors are judged against).
Errors compare(const Plan& plan, double t0, const ConfigVector& q, const VelocityVector& v,
               int horizon,
               const std::function<CentroidalInput(int, const CentroidalInput&)>& input,
               Errors& travel) {
  const model::Robot& robot = testing::mini_cheetah();
  model::Data data(robot.model);
  CentroidalMpcSettings s;
  s.horizon = horizon;
  CentroidalMpc mpc(robot.model, robot.foot_frames, s);
  mpc.build(plan, ReferenceClock::uniform(t0), q, v);
  VecX u(kInputSize * horizon);
  for (int i = 0; i < horizon; ++i)
    u.segment<kInputSize>(kInputSize * i) =
        input(i, mpc.input_reference()[static_cast<std::size_t>(i)]);
  std::vector<CentroidalState> predicted;
  mpc.predict(u, predicted);

  const NonlinearState start{q, model::centroidal_momentum(robot.model, data, q, v),
                             v.tail<kNumJoints>()};
  const Quat start_orientation(q[6], q[3], q[4], q[5]);
  NonlinearState x = start;
  Errors e;
  travel = Errors{};
  const auto upd = [](double& m, double value) { m = std::max(m, value); };
  for (int i = 0; i < horizon; ++i) {
    x = rk4(robot, data, x, u.segment<kInputSize>(kInputSize * i), s.time_step, 20);
    const CentroidalState& p = predicted[static_cast<std::size_t>(i)];
    const Quat orientation(x.q[6], x.q[3], x.q[4], x.q[5]);
    upd(e.momentum, (p.segment<6>(kMomentum) - x.h).norm());
    upd(e.position, (p.segment<3>(kBasePosition) - x.q.head<3>()).norm());
    upd(e.orientation,
        rotation_angle_between(quaternion_from_rpy(p.segment<3>(kBaseOrientation)), orientation));
    upd(e.joints,
        (p.segment<kNumJoints>(kJointPosition) - x.q.tail<kNumJoints>()).cwiseAbs().maxCoeff());
    upd(e.joint_rates, (p.segment<kNumJoints>(kJointVelocity) - x.qd).cwiseAbs().maxCoeff());
    upd(travel.momentum, (x.h - start.h).norm());
    upd(travel.position, (x.q.head<3>() - start.q.head<3>()).norm());
    upd(travel.orientation, rotation_angle_between(orientation, start_orientation));
  }
  return e;
}

// The robot off the plan by `scale` times a fixed deviation (position, orientation, joints,
// base twist).
void deviate(const ReferencePoint& ref, double scale, ConfigVector& q, VelocityVector& v) {
  q = ref.knot.q;
  q.head<3>() += scale * Vec3(0.01, -0.01, 0.02);
  const Quat o = quaternion_from_rpy(ref.rpy + scale * Vec3(0.05, -0.04, 0.08));
  q.segment<4>(3) << o.x(), o.y(), o.z(), o.w();
  for (int j = 0; j < kNumJoints; ++j) q[7 + j] += scale * 0.08 * std::cos(1.3 * j);
  v = ref.knot.v;
  v.head<6>() += scale * (Vec6() << 0.2, -0.1, 0.1, 0.5, -0.4, 0.6).finished();
}

void report(const char* what, int horizon, const Errors& e, const Errors& travel) {
  std::cout << what << " N " << horizon << ": prediction error |h| " << e.momentum << ", |p| "
            << e.position << " m, angle " << e.orientation << " rad; the motion meanwhile: |h| "
            << travel.momentum << ", |p| " << travel.position << " m, angle " << travel.orientation
            << " rad\n";
}

// In flight (a twist at about 8 rad/s), with inputs off the plan's.
TEST(Prediction, FlightTwistStaysCloseToTheNonlinearModel) {
  const model::Robot& robot = testing::mini_cheetah();
  const double m = model::total_mass(robot.model);
  ConfigVector q0 = testing::standing_configuration(robot, Vec3::Zero(), 0.5);
  Vec6 h0;
  h0 << m * 0.5, 0.0, m * 2.0, 0.0, 0.0, 1.2;  // moving forward and up, spinning about z
  const JointVector stand = q0.tail<kNumJoints>();
  testing::JointMotion joints{[stand](double t) {
                                JointVector q = stand;
                                for (int j = 0; j < kNumJoints; ++j)
                                  q[j] += 0.4 * std::sin(9 * t + 0.7 * j);
                                return q;
                              },
                              [](double t) {
                                JointVector qd;
                                for (int j = 0; j < kNumJoints; ++j)
                                  qd[j] = 0.4 * 9 * std::cos(9 * t + 0.7 * j);
                                return qd;
                              }};
  const Plan plan =
      testing::make_plan(testing::ballistic_trajectory(robot, q0, h0, joints, 0.4, 0.01));
  const auto inputs = [](int i, const CentroidalInput& ur) {
    CentroidalInput u = ur;
    for (int j = 0; j < kNumJoints; ++j) u[kJointAcceleration + j] += 20.0 * std::sin(i + j);
    return u;
  };
  const double t0 = 0.1;
  ReferencePoint ref;
  plan.sample(t0, ref);
  for (int horizon : {5, 10}) {
    ConfigVector q;
    VelocityVector v;
    Errors travel;
    // On the plan, only the discretization (A~ held over each 10 ms step) is left.
    const Errors on_plan = compare(plan, t0, ref.knot.q, ref.knot.v, horizon, inputs, travel);
    report("flight, on the plan,", horizon, on_plan, travel);
    EXPECT_LT(on_plan.orientation, 0.005 * travel.orientation);
    EXPECT_LT(on_plan.position, 0.005 * travel.position);
    // Off the plan, H(q_ref) is not H(q): the error is first order in the deviation and stays
    // a small fraction of the motion over the horizon.
    deviate(ref, 0.5, q, v);
    const Errors off = compare(plan, t0, q, v, horizon, inputs, travel);
    report("flight, off the plan,", horizon, off, travel);
    deviate(ref, 0.25, q, v);
    Errors travel_quarter;
    const Errors quarter = compare(plan, t0, q, v, horizon, inputs, travel_quarter);
    // Exact in flight: h, q_j and qd_j are linear in the inputs.
    EXPECT_LT(off.momentum, 1e-9);
    EXPECT_LT(off.joints, 1e-10);
    EXPECT_LT(off.joint_rates, 1e-10);
    EXPECT_LT(off.position, 0.01 * travel.position);
    EXPECT_LT(off.orientation, (horizon == 5 ? 0.06 : 0.1) * travel.orientation);
    const double ratio =
        (quarter.orientation - on_plan.orientation) / (off.orientation - on_plan.orientation);
    EXPECT_GT(ratio, 0.4) << "not first order in the deviation";
    EXPECT_LT(ratio, 0.6) << "not first order in the deviation";
  }
}

// In stance, with forces off the plan's: the moment arms are the plan's feet and CoM (eq. 9).
TEST(Prediction, StanceWithForcesStaysCloseToTheNonlinearModel) {
  const model::Robot& robot = testing::mini_cheetah();
  const Plan plan = testing::make_plan(
      testing::standing_trajectory(robot, testing::standing_configuration(robot), 0.3, 0.01));
  const auto inputs = [](int i, const CentroidalInput& ur) {
    CentroidalInput u = ur;
    // Joint accelerations stay the plan's (zero), so the stance feet stay where they are.
    for (int leg = 0; leg < kNumLegs; ++leg)
      u.segment<3>(3 * leg) += Vec3(3, -2, 10) * std::cos(i + leg);
    return u;
  };
  ReferencePoint ref;
  plan.sample(0.05, ref);
  for (int horizon : {5, 10}) {
    ConfigVector q;
    VelocityVector v;
    Errors travel;
    const Errors on_plan = compare(plan, 0.05, ref.knot.q, ref.knot.v, horizon, inputs, travel);
    report("stance, on the plan,", horizon, on_plan, travel);
    // The moment arms are the plan's: the robot's CoM moves meanwhile (and in this model,
    // without a ground, its feet do too), which is what the error is made of. It grows with
    // the horizon and with the deviation from the plan (docs/control.md).
    const double k = horizon == 5 ? 1.0 : 2.5;
    EXPECT_LT(on_plan.momentum, 0.03 * k * travel.momentum);
    EXPECT_LT(on_plan.position, 0.02 * k * travel.position);
    EXPECT_LT(on_plan.orientation, 0.12 * k * travel.orientation);
    // Off the plan: the error is first order in the deviation; its size for a deviation of
    // (3 mm, 0.02 rad, joints 0.02 rad, twist 0.1 m/s, 0.2 rad/s) is bounded below.
    deviate(ref, 0.25, q, v);
    const Errors off = compare(plan, 0.05, q, v, horizon, inputs, travel);
    report("stance, off the plan,", horizon, off, travel);
    deviate(ref, 0.5, q, v);
    const Errors twice = compare(plan, 0.05, q, v, horizon, inputs, travel);
    EXPECT_LT(off.momentum, horizon == 5 ? 0.05 : 0.15);
    EXPECT_LT(off.position, horizon == 5 ? 2e-4 : 8e-4);
    EXPECT_LT(off.orientation, horizon == 5 ? 0.012 : 0.06);
    const double ratio =
        (off.orientation - on_plan.orientation) / (twice.orientation - on_plan.orientation);
    EXPECT_GT(ratio, 0.35) << "not first order in the deviation";
    EXPECT_LT(ratio, 0.65) << "not first order in the deviation";
  }
}

}  // namespace
}  // namespace mato::control
