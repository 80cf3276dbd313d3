// The knot constraints (knot_constraints.hpp): each term's rows against values computed by hand
// from the geometry, their Jacobians against finite differences through the action models
// (forces and impulses depend on the state and the torques), and the augmented-Lagrangian term
// and multiplier update against their defining formulas.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "mato/model/center_of_mass.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/kinematics.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/wholebody/knot_constraints.hpp"
#include "mato/wholebody/wholebody_actions.hpp"
#include "test_support.hpp"

namespace mato::wholebody {
namespace {

using test::mini_cheetah;

using test::shared_model;

const ConstraintGroup& group(const KnotConstraints& c, const std::string& name) {
  for (const ConstraintGroup& g : c.groups()) {
    if (g.name == name) return g;
  }
  throw std::runtime_error("no constraint group " + name);
}

double body_weight() { return model::total_mass(*shared_model()) * 9.81; }

KnotConstraintSettings settings_for(KnotConstraintKind kind, const motion::ContactSet& contacts,
                                    const motion::ContactSet& landing = {}) {
  KnotConstraintSettings s;
  s.kind = kind;
  s.contacts = contacts;
  s.landing = landing;
  for (auto& n : s.normals) n = Vec3::UnitZ();
  s.friction = 0.6;
  s.body_weight = body_weight();
  s.foot_radius = mini_cheetah().config.foot_radius;
  s.terrain = std::make_shared<const motion::Terrain>(motion::Terrain::flat());
  s.torque_speed.fill(model::TorqueSpeedLine{40.0, 80.0});
  return s;
}

KnotConstraints make(const KnotConstraintSettings& s) {
  return KnotConstraints(shared_model(), mini_cheetah().foot_frames, s);
}

// The rows of c at (q, v, u) with contact forces lambda, the kinematics of q computed into data
// through the knot's shared data, as the action models do.
VecX rows_of(const KnotConstraints& c, model::Data& data, const VecX& q, const VecX& v,
             const VecX& u, const VecX& lambda) {
  KnotShared shared(*shared_model());
  VecX x(q.size() + v.size());
  x << q, v;
  update_knot_shared(*shared_model(), data, shared, x, lambda);
  auto work = c.create_data(&shared);
  c.evaluate(*work, x, u);
  return work->g;
}

TEST(KnotConstraints, FrictionRowsAreTheInscribedPyramidInBodyWeights) {
  const motion::ContactSet one{true, false, false, false};
  const KnotConstraints c = make(settings_for(KnotConstraintKind::Running, one));
  model::Data data(*shared_model());
  const VecX q = test::standing_configuration(mini_cheetah());
  model::forward_kinematics(*shared_model(), data, q);
  const VecX v = VecX::Zero(18), u = VecX::Zero(12);
  // f = (10, 0, 10) N: |f_t| / f_n = 1 > mu = 0.6. The inscribed pyramid's x face is
  // f_x - (0.6 / sqrt 2) f_z = 10 - 4.243 = 5.757 N.
  const VecX f = Vec3(10.0, 0.0, 10.0);
  VecX rows = rows_of(c, data, q, v, u, f);
  const ConstraintGroup& g = group(c, "friction");
  ASSERT_EQ(g.size, 5);
  const double w = body_weight();
  EXPECT_NEAR(rows[g.offset + 0], -10.0 / w, 1e-12);  // -f_n <= 0
  const double m = 0.6 / std::sqrt(2.0);
  double worst = -1e9;
  for (int i = 1; i < 5; ++i) worst = std::max(worst, rows[g.offset + i]);
  EXPECT_NEAR(worst, (10.0 - m * 10.0) / w, 1e-12);
  // A force inside the inscribed pyramid violates nothing.
  rows = rows_of(c, data, q, v, u, Vec3(2.0, 2.0, 10.0));
  for (int i = 0; i < 5; ++i) EXPECT_LT(rows[g.offset + i], 0.0);
}

TEST(KnotConstraints, TouchdownAndClearanceRowsAreSignedSphereDistances) {
  const model::Robot& robot = mini_cheetah();
  const model::Model& m = *shared_model();
  model::Data data(m);
  VecX q = test::standing_configuration(robot);
  q[2] += 0.003;  // every foot sphere 3 mm above the flat ground
  model::forward_kinematics(m, data, q);
  const VecX v = VecX::Zero(18);
  // Impact knot, FR landing: touchdown row = +3 mm / 0.1 m.
  const motion::ContactSet fr{true, false, false, false};
  const KnotConstraints impact = make(settings_for(KnotConstraintKind::Impact, fr, fr));
  const VecX w1 = rows_of(impact, data, q, v, VecX(), VecX::Zero(3));
  const ConstraintGroup& td = group(impact, "touchdown");
  ASSERT_EQ(td.size, 1);
  EXPECT_EQ(td.kind, ConstraintKind::Equality);
  const Vec3 foot = model::frame_placement(m, data, robot.foot_frames[0]).translation;
  EXPECT_NEAR(w1[td.offset], (foot.z() - robot.config.foot_radius) / 0.1, 1e-12);
  // The standing pose puts the sphere centres at foot_radius (robot YAML, checked there by
  // forward kinematics to 1e-6 m).
  EXPECT_NEAR(w1[td.offset], 0.003 / 0.1, 1e-4);
  // Running knot, FR in stance: the three swing feet 3 mm clear (rows -0.03); 5 mm into an
  // incline raised under them, they violate by 5 mm along its normal.
  const KnotConstraints running = make(settings_for(KnotConstraintKind::Running, fr));
  VecX w2 = rows_of(running, data, q, v, VecX::Zero(12), VecX::Zero(3));
  const ConstraintGroup& cl = group(running, "clearance");
  ASSERT_EQ(cl.size, 3);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(w2[cl.offset + i], -0.003 / 0.1, 1e-4);
  auto s = settings_for(KnotConstraintKind::Running, fr);
  motion::Terrain ramp = motion::Terrain::flat();
  const double angle = 0.2;
  ramp.inclines.push_back({{-1.0, 1.0, -1.0, 1.0}, Vec3(0.0, 0.0, 0.0), angle, 0.0});
  const Vec3 hl = model::frame_placement(m, data, robot.foot_frames[3]).translation;
  // Lift the ramp so that HL's sphere centre sits 5 mm deep along the normal.
  const double h_at = std::tan(angle) * hl.x();
  const double depth = 0.005;
  ramp.inclines.back().origin.z() =
      hl.z() - h_at - (robot.config.foot_radius - depth) / std::cos(angle);
  s.terrain = std::make_shared<const motion::Terrain>(ramp);
  const KnotConstraints on_ramp = make(s);
  w2 = rows_of(on_ramp, data, q, v, VecX::Zero(12), VecX::Zero(3));
  EXPECT_NEAR(w2[group(on_ramp, "clearance").offset + 2], depth / 0.1,
              1e-9);  // HL is the 3rd swing leg
}

TEST(KnotConstraints, JointAndMotorRowsAreRelativeToTheirLimits) {
  const model::Model& m = *shared_model();
  const KnotConstraints c = make(settings_for(KnotConstraintKind::Running, {}));
  model::Data data(m);
  VecX q = test::standing_configuration(mini_cheetah());
  q[7 + 2] = m.upper_position_limit[7 + 2] + 0.05;  // FR knee 0.05 rad past its limit
  model::forward_kinematics(m, data, q);
  VecX v = VecX::Zero(18);
  v[6 + 1] = -1.1 * m.velocity_limit[6 + 1];  // FR hip 10 % over its speed, backwards
  VecX u = VecX::Zero(12);
  u[0] = 1.02 * m.effort_limit[6];  // FR abad 2 % over its torque
  u[1] = -20.0;                     // hip: -20 N m at -49.5 rad/s
  const VecX rows = rows_of(c, data, q, v, u, VecX());
  EXPECT_NEAR(rows[group(c, "joint_position").offset + 2 * 2], 0.05, 1e-12);
  EXPECT_NEAR(rows[group(c, "joint_velocity").offset + 2 * 1 + 1], 0.1, 1e-12);
  EXPECT_NEAR(rows[group(c, "torque").offset + 0], 0.02, 1e-12);
  // |tau| + (40 / 80) |w| = 20 + 24.75 = 44.75 against 40: 11.9 % over the line.
  const ConstraintGroup& ts = group(c, "torque_speed");
  double worst = -1e9;
  for (int i = 4; i < 8; ++i) worst = std::max(worst, rows[ts.offset + i]);
  EXPECT_NEAR(worst, (20.0 + 0.5 * 1.1 * m.velocity_limit[7] - 40.0) / 40.0, 1e-12);
}

// The rows an action model computed at (x, u), through its data.
VecX rows_at(const ocp::ActionModel& model, ocp::ActionData& data, const VecX& x, const VecX& u) {
  model.calc(data, x, u);
  return static_cast<WholeBodyData&>(data).constraint_work->g;
}

StanceFeet feet_of(const motion::ContactSet& contacts) {
  return test::stance_feet_at_stand(mini_cheetah(), contacts, Vec3::Zero());
}

KnotCost quiet_cost(KnotKind kind, const motion::ContactSet& stance) {
  KnotCostSettings s;
  s.kind = kind;
  s.scale = kind == KnotKind::Running ? 0.01 : 1.0;
  s.stance = stance;
  s.target.posture = test::standing_configuration(mini_cheetah());
  s.target.velocity = VecX::Zero(18);
  return KnotCost(shared_model(), mini_cheetah().foot_frames, s);
}

// Jacobians of every row against central differences, and the cost's gradient (which now holds
// the augmented-Lagrangian term, with multipliers and a penalty that make rows active).
void check_rows(const ocp::ActionModel& model, const KnotConstraints& c, const VecX& x,
                const VecX& u) {
  const ocp::State& state = model.state();
  auto data = model.create_data();
  model.calc(*data, x, u);
  model.calc_diff(*data, x, u);
  const auto& work = *static_cast<WholeBodyData&>(*data).constraint_work;
  auto scratch = model.create_data();
  MatX fd(c.size(), state.ndx());
  VecX dx = VecX::Zero(state.ndx());
  const double h = 1e-6;
  for (int i = 0; i < state.ndx(); ++i) {
    dx.setZero();
    dx[i] = h;
    const VecX up = rows_at(model, *scratch, state.integrate(x, dx), u);
    dx[i] = -h;
    const VecX down = rows_at(model, *scratch, state.integrate(x, dx), u);
    fd.col(i) = (up - down) / (2.0 * h);
  }
  EXPECT_LT((work.Gx - fd).norm(), 1e-5 * (1.0 + fd.norm())) << model.name();
  for (const ConstraintGroup& g : c.groups()) {
    const double e =
        (work.Gx.middleRows(g.offset, g.size) - fd.middleRows(g.offset, g.size)).norm();
    if (e > 1e-5 * (1.0 + fd.norm())) {
      ADD_FAILURE()
          << model.name() << ": group " << g.name << " Gx off by " << e << "\nq part\n"
          << (work.Gx.middleRows(g.offset, g.size) - fd.middleRows(g.offset, g.size)).leftCols(18)
          << "\nfd\n"
          << fd.middleRows(g.offset, g.size).leftCols(18);
    }
  }
  if (u.size() > 0) {
    MatX fu(c.size(), u.size());
    for (int i = 0; i < u.size(); ++i) {
      VecX a = u, b = u;
      a[i] += h;
      b[i] -= h;
      fu.col(i) = (rows_at(model, *scratch, x, a) - rows_at(model, *scratch, x, b)) / (2.0 * h);
    }
    EXPECT_LT((work.Gu - fu).norm(), 1e-5 * (1.0 + fu.norm())) << model.name();
  }
  const VecX Lx_fd = test::manifold_gradient(state, x, [&](const VecX& y) {
    model.calc(*scratch, y, u);
    return scratch->cost;
  });
  EXPECT_LT((data->Lx - Lx_fd).norm(), 2e-5 * (1.0 + Lx_fd.norm())) << model.name();
}

void activate(const KnotConstraints& c, std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  ConstraintMultipliers& mu = c.multipliers();
  for (int i = 0; i < c.size(); ++i) mu.lambda[i] = uni(rng);
  mu.penalty = 50.0;
}

TEST(KnotConstraints, JacobiansMatchFiniteDifferencesThroughTheActionModels) {
  std::mt19937 rng(5);
  const auto state = std::make_shared<MultibodyState>(shared_model());
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (const motion::ContactSet& stance :
       {motion::ContactSet{true, true, true, true}, motion::ContactSet{true, false, false, true},
        motion::ContactSet{}}) {
    // The first leg in stance has just landed: its foothold rows are checked too.
    motion::ContactSet landed{};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (stance[static_cast<std::size_t>(leg)]) {
        landed[static_cast<std::size_t>(leg)] = true;
        break;
      }
    }
    KnotConstraintSettings s = settings_for(KnotConstraintKind::Running, stance, landed);
    for (auto& n : s.normals) n = Vec3(0.1, -0.05, 1.0).normalized();
    // Lift-off caps on the stance legs: the liftoff_ramp rows through the contact dynamics.
    for (int leg = 0; leg < kNumLegs; ++leg)
      if (stance[static_cast<std::size_t>(leg)])
        s.liftoff_force_cap[static_cast<std::size_t>(leg)] = 10.0 + 15.0 * leg;
    const KnotConstraints c = make(s);
    activate(c, rng);
    const ContactActionModel model(state, 0.01, feet_of(stance), ContactSettings{},
                                   quiet_cost(KnotKind::Running, stance), c);
    VecX x = test::random_state(mini_cheetah(), rng, 0.15);
    VecX u(12);
    for (int j = 0; j < 12; ++j) u[j] = 10.0 * uni(rng);
    check_rows(model, c, x, u);
  }
  const motion::ContactSet all{true, true, true, true};
  const motion::ContactSet landing{true, false, true, false};
  const KnotConstraints ci = make(settings_for(KnotConstraintKind::Impact, all, landing));
  activate(ci, rng);
  const ImpulseActionModel impulse(state, feet_of(all), ContactSettings{},
                                   quiet_cost(KnotKind::Impact, landing), ci);
  check_rows(impulse, ci, test::random_state(mini_cheetah(), rng, 0.15), VecX());
  // The terminal knot: clearance of its swing feet, stance_speed of its stance feet, the final
  // orientation (a turn of 2.5 rad in yaw, so the rotation error is far from the identity).
  const motion::ContactSet hind{false, false, true, true};
  KnotConstraintSettings st = settings_for(KnotConstraintKind::Terminal, hind);
  st.final_orientation = motion::quaternion_from_rpy(Vec3(0.3, -0.2, 2.5));
  const KnotConstraints ct = make(st);
  EXPECT_EQ(group(ct, "clearance").size, 2);
  EXPECT_EQ(group(ct, "stance_speed").size, 12);
  EXPECT_EQ(group(ct, "final_orientation").size, 3);
  activate(ct, rng);
  const TerminalActionModel terminal(state, quiet_cost(KnotKind::Terminal, hind), ct);
  VecX xt = test::random_state(mini_cheetah(), rng, 0.15);
  xt.segment<4>(3) =
      (Eigen::AngleAxisd(0.4, Vec3(1.0, 2.0, -1.0).normalized()) * *st.final_orientation).coeffs();
  check_rows(terminal, ct, xt, VecX());
}

// The final orientation rows are the rotation vector from the required orientation to the
// base's, in the world frame (rad): a base turned 0.4 rad about an axis reads 0.4 times it.
TEST(KnotConstraints, FinalOrientationRowsAreTheWorldRotationVector) {
  const motion::ContactSet all{true, true, true, true};
  KnotConstraintSettings s = settings_for(KnotConstraintKind::Terminal, all);
  s.final_orientation = motion::quaternion_from_rpy(Vec3(0.0, 0.0, 3.141592653589793));
  const KnotConstraints c = make(s);
  const ConstraintGroup& g = group(c, "final_orientation");
  EXPECT_EQ(g.kind, ConstraintKind::Equality);
  const Vec3 axis = Vec3(1.0, 2.0, -1.0).normalized();
  VecX q = test::standing_configuration(mini_cheetah());
  q.segment<4>(3) = (Eigen::AngleAxisd(0.4, axis) * *s.final_orientation).coeffs();
  const model::Model& m = *shared_model();
  model::Data data(m);
  model::forward_kinematics(m, data, q);
  const VecX rows = rows_of(c, data, q, VecX::Zero(m.nv), VecX(), VecX());
  EXPECT_LT((rows.segment<3>(g.offset) - 0.4 * axis).norm(), 1e-12);
}

// A proximal row (the foothold) keeps its own fixed penalty and no multiplier: its target (the
// anchor) moves between solves, and a multiplier would pin the foot to the first one.
TEST(KnotConstraints, ProximalRowsHaveAFixedPenaltyAndNoMultiplier) {
  const motion::ContactSet stance{true, true, false, false};
  const KnotConstraints c =
      make(settings_for(KnotConstraintKind::Running, stance, {true, false, false, false}));
  const ConstraintGroup& foothold = group(c, "foothold");
  EXPECT_EQ(foothold.kind, ConstraintKind::Proximal);
  EXPECT_EQ(foothold.size, 2);
  auto work = c.create_data(nullptr);  // rows set by hand below
  work->g.setConstant(-1.0);           // every inequality inactive at lambda 0
  work->g[foothold.offset] = 0.3;
  work->g[foothold.offset + 1] = -0.4;
  ConstraintMultipliers& mu = c.multipliers();
  mu.lambda.setZero();
  mu.lambda[foothold.offset] = 7.0;  // ignored: a proximal row has no multiplier
  mu.penalty = 1e6;                  // ignored: its penalty is its own
  mu.proximal_penalty = 10.0;
  EXPECT_NEAR(c.penalty_value(*work), 0.5 * 10.0 * (0.09 + 0.16), 1e-12);
  c.update_multipliers(*work);
  EXPECT_EQ(mu.lambda[foothold.offset], 0.0);
  EXPECT_EQ(mu.lambda[foothold.offset + 1], 0.0);
  const std::vector<double> v = c.violations(*work);
  for (std::size_t i = 0; i < c.groups().size(); ++i) {
    if (c.groups()[i].name == "foothold") {
      EXPECT_NEAR(v[i], 0.4, 1e-12);
    }
  }
}

TEST(KnotConstraints, PenaltyAndMultiplierUpdateFollowTheirFormulas) {
  const KnotConstraints c = make(settings_for(
      KnotConstraintKind::Impact, {true, false, false, false}, {true, false, false, false}));
  auto work = c.create_data(nullptr);  // rows set by hand below
  ConstraintMultipliers& mu = c.multipliers();
  mu.penalty = 4.0;
  work->g.setConstant(-1.0);
  const ConstraintGroup& eq = group(c, "touchdown");
  const ConstraintGroup& ineq = group(c, "impulse_friction");
  work->g[eq.offset] = 0.5;
  work->g[ineq.offset] = 0.25;
  mu.lambda.setZero();
  mu.lambda[eq.offset] = 1.0;
  mu.lambda[ineq.offset + 1] = 2.0;  // its row g = -1: max(0, 2 - 4) = 0
  // Equality: 1 * 0.5 + 4 * 0.25 / 2 = 1; inequality active: (0 + 4 * 0.25)^2 / 8 = 0.125;
  // inactive with lambda 2: (0 - 4) / 8 = -0.5.
  EXPECT_NEAR(c.penalty_value(*work), 1.0 + 0.125 - 0.5, 1e-12);
  c.update_multipliers(*work);
  EXPECT_NEAR(mu.lambda[eq.offset], 3.0, 1e-12);
  EXPECT_NEAR(mu.lambda[ineq.offset], 1.0, 1e-12);
  EXPECT_EQ(mu.lambda[ineq.offset + 1], 0.0);
  const std::vector<double> v = c.violations(*work);
  for (std::size_t i = 0; i < c.groups().size(); ++i) {
    if (c.groups()[i].name == "touchdown") {
      EXPECT_EQ(v[i], 0.5);
    }
    if (c.groups()[i].name == "impulse_friction") {
      EXPECT_EQ(v[i], 0.25);
    }
  }
}

}  // namespace
}  // namespace mato::wholebody
