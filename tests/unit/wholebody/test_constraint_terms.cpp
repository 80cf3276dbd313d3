// The knot's constraint terms (knot_constraints.hpp), each alone: its Jacobian over the state
// tangent and the controls against central differences of its rows (ocp::check_residual_jacobian,
// over every tangent column, so a dependence on a column the term does not declare fails too),
// at a point where its rows and Jacobian are not trivially zero. What the terms read (kinematics,
// forces or impulses with their derivatives, anchors, the stance feet's d(J v)/dq) comes from
// mato::model's dynamics at each perturbed point, not from the action models. CMake runs each
// kind as its own ctest (test_wholebody_constraint_<kind>).
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mato/model/center_of_mass.hpp"
#include "mato/model/contact_dynamics.hpp"
#include "mato/model/derivatives.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/ocp/derivative_check.hpp"
#include "mato/wholebody/clearance_constraint.hpp"
#include "mato/wholebody/final_orientation_constraint.hpp"
#include "mato/wholebody/foothold_constraint.hpp"
#include "mato/wholebody/force_step_constraint.hpp"
#include "mato/wholebody/friction_constraint.hpp"
#include "mato/wholebody/joint_bounds.hpp"
#include "mato/wholebody/knot_constraints.hpp"
#include "mato/wholebody/liftoff_ramp_constraint.hpp"
#include "mato/wholebody/stance_speed_constraint.hpp"
#include "mato/wholebody/torque_speed_constraint.hpp"
#include "mato/wholebody/touchdown_constraint.hpp"
#include "test_support.hpp"

namespace mato::wholebody {
namespace {

using test::mini_cheetah;
using test::shared_model;

// Where the knot's forces come from: the contact dynamics of a running knot, the impulse of a
// touchdown, or none (a terminal knot: its stance feet's d(J v)/dq from the kinematics).
enum class Source { Running, Impact, Terminal };

double body_weight() { return model::total_mass(*shared_model()) * 9.81; }

// A ramp under every foot of the stand, lifted so that the feet spheres are a few mm off it: the
// terrain distance's gradient is its tilted normal.
std::shared_ptr<const motion::Terrain> ramp() {
  motion::Terrain t = motion::Terrain::flat(-1.0);
  t.inclines.push_back({{-2.0, 2.0, -2.0, 2.0}, Vec3(0.0, 0.0, -0.02), 0.15, 0.4});
  return std::make_shared<const motion::Terrain>(t);
}

// One knot's point (x, u) and the shared data its terms read, refreshed at every point of a check.
struct Point {
  Source source = Source::Running;
  motion::ContactSet contacts{};
  std::shared_ptr<const MultibodyState> state = std::make_shared<MultibodyState>(shared_model());
  std::vector<model::FrameIndex> frames;
  std::vector<Vec3> anchors;
  // The neighbour forces of the force_step rows, one per contact (fixed: the previous iterate's).
  std::vector<Vec3> previous_forces, next_forces;
  model::Data pin{*shared_model(), kNumLegs};
  model::Data scratch{*shared_model(), kNumLegs};
  model::DerivativeData deriv{*shared_model(), kNumLegs};
  KnotShared shared{*shared_model()};
  VecX x, u, tau, lambda, zero_a;
  MatX lambda_x, lambda_u;

  Point(Source s, const motion::ContactSet& stance, std::uint32_t seed)
      : source(s), contacts(stance) {
    const model::Model& m = *shared_model();
    const StanceFeet feet =
        test::stance_feet_at_stand(mini_cheetah(), stance, Vec3(0.01, -0.02, 0.0));
    frames = feet.frames;
    anchors = feet.anchors;
    std::mt19937 rng(seed);
    x = test::random_state(mini_cheetah(), rng, 0.15);
    const int nj = m.nv - 6;
    u = source == Source::Running ? VecX(VecX::LinSpaced(nj, -8.0, 9.0)) : VecX();
    tau = VecX::Zero(m.nv);
    zero_a = VecX::Zero(m.nv);
    const auto n = static_cast<Eigen::Index>(3 * frames.size());
    lambda = VecX::Zero(source == Source::Terminal ? 0 : n);
    lambda_x = MatX::Zero(lambda.size(), 2 * m.nv);
    lambda_u = MatX::Zero(lambda.size(), u.size());
    for (std::size_t c = 0; c < frames.size(); ++c) {
      previous_forces.emplace_back(1.0 + c, -2.0, 20.0 + 3.0 * c);
      next_forces.emplace_back(-1.5, 0.5 * c, 25.0 - 2.0 * c);
    }
  }

  int nu() const { return static_cast<int>(u.size()); }

  void refresh(const ConstVecRef& xi, const ConstVecRef& ui, bool diff) {
    const model::Model& m = *shared_model();
    const auto q = xi.head(m.nq);
    const auto v = xi.tail(m.nv);
    const auto n = static_cast<Eigen::Index>(3 * frames.size());
    model::ContactOptions options;
    const ContactSettings defaults;
    options.baumgarte_velocity = defaults.baumgarte_velocity;
    options.baumgarte_position = defaults.baumgarte_position;
    options.regularization = defaults.regularization;
    if (source == Source::Running && ui.size() > 0) tau.tail(m.nv - 6) = ui;
    switch (source) {
      case Source::Running:
        if (diff) {
          model::contact_dynamics_derivatives(m, deriv, q, v, tau, frames, options, anchors);
          lambda = deriv.lambda.head(n);
          lambda_x.leftCols(m.nv) = deriv.lambda_dq.topRows(n);
          lambda_x.rightCols(m.nv) = deriv.lambda_dv.topRows(n);
          lambda_u = deriv.lambda_dtau.topRows(n).rightCols(m.nv - 6);
        } else {
          model::contact_dynamics(m, scratch, q, v, tau, frames, options,
                                  std::span<const Vec3>(anchors));
          lambda = scratch.contact_forces();
        }
        break;
      case Source::Impact:
        if (diff) {
          model::impulse_dynamics_derivatives(m, deriv, q, v, frames, 0.0, defaults.regularization);
          lambda = deriv.lambda.head(n);
          lambda_x.leftCols(m.nv) = deriv.lambda_dq.topRows(n);
          lambda_x.rightCols(m.nv) = deriv.lambda_dv.topRows(n);
        } else {
          model::impulse_dynamics(m, scratch, q, v, frames, 0.0, defaults.regularization);
          lambda = scratch.contact_forces();
        }
        break;
      case Source::Terminal:
        if (diff) {
          model::kinematics_derivatives(m, deriv, q, v, zero_a);
          for (std::size_t c = 0; c < frames.size(); ++c) {
            const auto r = static_cast<Eigen::Index>(3 * c);
            model::frame_point_derivatives(
                m, deriv, frames[c], deriv.Jc.middleRows(r, 3), deriv.dvc_dq.middleRows(r, 3),
                deriv.dac_dq.middleRows(r, 3), deriv.dac_dv.middleRows(r, 3));
          }
        }
        break;
    }
    if (diff) {
      update_knot_shared(m, pin, shared, xi, lambda, lambda_x, lambda_u);
      shared.contact_dv_dq = &deriv.dvc_dq;
    } else {
      update_knot_shared(m, pin, shared, xi, lambda);
      shared.contact_dv_dq = nullptr;
    }
    shared.anchors = anchors;
    shared.previous_forces = previous_forces;
    shared.next_forces = next_forces;
  }

  ocp::SharedUpdate update() {
    return
        [this](const ConstVecRef& xi, const ConstVecRef& ui, bool diff) { refresh(xi, ui, diff); };
  }
};

struct TermCase {
  std::string name;  // the constraint kind (the ctest filters on it)
  Source source;
  motion::ContactSet contacts;
  std::function<std::shared_ptr<const ocp::Residual>(const Point&)> make;
  std::function<void(Point&)> prepare;  // moves the point where the rows are informative
  double tolerance;
};

void PrintTo(const TermCase& c, std::ostream* os) { *os << c.name; }

constexpr motion::ContactSet kFrHl{true, false, false, true};
constexpr motion::ContactSet kAll{true, true, true, true};
constexpr motion::ContactSet kFrFlHl{true, true, false, true};

std::array<Vec3, kNumLegs> tilted_normals() {
  std::array<Vec3, kNumLegs> n{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    n[static_cast<std::size_t>(leg)] = Vec3(0.1 * leg - 0.15, 0.05, 1.0).normalized();
  }
  return n;
}

std::vector<TermCase> term_cases() {
  const auto m = shared_model();
  const auto feet = mini_cheetah().foot_frames;
  const double radius = mini_cheetah().config.foot_radius;
  const int ndx = 2 * m->nv, nj = m->nv - 6;
  auto nothing = [](Point&) {};
  return {
      {"friction", Source::Running, kFrHl,
       [=](const Point&) {
         return std::make_shared<FrictionConstraint>(ndx, nj, kFrHl, tilted_normals(), 0.6,
                                                     body_weight());
       },
       nothing, 2e-5},
      // FR and HL capped (rows), FL standing on (no row); caps below the forces at the point.
      {"liftoff_ramp", Source::Running, kFrFlHl,
       [=](const Point&) {
         return std::make_shared<LiftoffRampConstraint>(
             ndx, nj, kFrFlHl, tilted_normals(),
             std::array<double, kNumLegs>{5.0, kNoCap, kNoCap, 12.0}, body_weight());
       },
       nothing, 2e-5},
      // FR against the knot before, FL against the one after, HL against both.
      {"force_step", Source::Running, kFrFlHl,
       [=](const Point&) {
         return std::make_shared<ForceStepConstraint>(
             ndx, nj, kFrFlHl, motion::ContactSet{true, false, false, true},
             motion::ContactSet{false, true, false, true}, 3.0, body_weight());
       },
       nothing, 2e-5},
      {"impulse_friction", Source::Impact, kAll,
       [=](const Point&) {
         return std::make_shared<FrictionConstraint>(ndx, 0, kAll, tilted_normals(), 0.6,
                                                     body_weight() * 0.01);
       },
       nothing, 2e-5},
      {"clearance", Source::Running, kFrHl,
       [=](const Point&) {
         return std::make_shared<ClearanceConstraint>(
             m, feet, nj, motion::ContactSet{false, true, true, false}, ramp(), radius,
             std::array<double, kNumLegs>{0.0, 0.01, 0.02, 0.0});
       },
       nothing, 1e-6},
      {"touchdown", Source::Impact, kAll,
       [=](const Point&) {
         return std::make_shared<TouchdownConstraint>(m, feet, 0, kFrHl, ramp(), radius);
       },
       nothing, 1e-6},
      {"foothold", Source::Running, kFrFlHl,
       [=](const Point&) {
         return std::make_shared<FootholdConstraint>(m, feet, nj, kFrFlHl,
                                                     motion::ContactSet{false, true, false, true});
       },
       nothing, 1e-6},
      {"stance_speed", Source::Running, kFrHl,
       [=](const Point&) {
         return std::make_shared<StanceSpeedConstraint>(m, feet, nj, kFrHl, 0.05);
       },
       nothing, 1e-6},
      // The terminal knot's stance feet: d(J v)/dq from the kinematics derivatives alone.
      {"stance_speed_terminal", Source::Terminal, kFrFlHl,
       [=](const Point&) {
         return std::make_shared<StanceSpeedConstraint>(m, feet, 0, kFrFlHl, 0.05);
       },
       nothing, 1e-6},
      // A turn of 2.5 rad in yaw, the base 0.4 rad from it: far from the identity.
      {"final_orientation",
       Source::Terminal,
       {},
       [=](const Point&) {
         return std::make_shared<FinalOrientationConstraint>(
             ndx, 0, motion::quaternion_from_rpy(Vec3(0.3, -0.2, 2.5)));
       },
       [](Point& p) {
         p.x.segment<4>(3) = (Eigen::AngleAxisd(0.4, Vec3(1.0, 2.0, -1.0).normalized()) *
                              motion::quaternion_from_rpy(Vec3(0.3, -0.2, 2.5)))
                                 .coeffs();
       },
       1e-6},
      {"joint_position", Source::Running, kFrHl,
       [=](const Point&) { return joint_position_bounds(*m, nj); }, nothing, 1e-6},
      {"joint_velocity", Source::Running, kFrHl,
       [=](const Point&) { return joint_velocity_bounds(*m, nj); }, nothing, 1e-6},
      {"torque", Source::Running, kFrHl, [=](const Point&) { return torque_bounds(*m); }, nothing,
       1e-6},
      // Every joint but the FL knee with a line (a joint without one has no rows).
      {"torque_speed", Source::Running, kFrHl,
       [=](const Point&) {
         std::array<std::optional<model::TorqueSpeedLine>, kNumJoints> lines;
         lines.fill(model::TorqueSpeedLine{40.0, 80.0});
         lines[5].reset();
         return std::make_shared<TorqueSpeedConstraint>(m, lines);
       },
       nothing, 1e-6},
  };
}

class ConstraintTerm : public ::testing::TestWithParam<TermCase> {};

TEST_P(ConstraintTerm, JacobianMatchesFiniteDifferences) {
  const TermCase& tc = GetParam();
  Point point(tc.source, tc.contacts, 31);
  tc.prepare(point);
  const auto term = tc.make(point);
  ASSERT_EQ(term->nu(), point.nu()) << tc.name;
  auto data = term->create_data(&point.shared);
  const ocp::DerivativeCheck check =
      ocp::check_residual_jacobian(*term, *data, *point.state, point.x, point.u, point.update());
  EXPECT_LT(check.worst_rel(), tc.tolerance)
      << tc.name << ": x " << check.x.abs << " (rel " << check.x.rel << "), u " << check.u.abs;
  // Neither the rows nor their Jacobian are trivially zero at the point.
  EXPECT_GT(data->r.norm(), 1e-3) << tc.name;
  EXPECT_GT(data->Rx.norm() + data->Ru.norm(), 1e-3) << tc.name;
  // calc and calc_diff give the same rows.
  const VecX from_diff = data->r;
  point.refresh(point.x, point.u, false);
  term->calc(*data, point.x, point.u);
  EXPECT_LT((data->r - from_diff).lpNorm<Eigen::Infinity>(), 1e-12) << tc.name;
}

INSTANTIATE_TEST_SUITE_P(Kind, ConstraintTerm, ::testing::ValuesIn(term_cases()),
                         [](const auto& test_case) { return test_case.param.name; });

// KnotConstraints registers each knot kind's terms by name, in order, and their stacked rows'
// Jacobians (the margin included) pass the set's own check.
std::vector<std::string> term_names(const KnotConstraints& c) {
  std::vector<std::string> names;
  for (const ocp::ConstraintTerm& t : c.terms().terms()) names.push_back(t.name);
  return names;
}

KnotConstraintSettings knot_settings(KnotConstraintKind kind, const motion::ContactSet& contacts,
                                     const motion::ContactSet& landing = {}) {
  KnotConstraintSettings s;
  s.kind = kind;
  s.contacts = contacts;
  s.landing = landing;
  s.normals = tilted_normals();
  s.body_weight = body_weight();
  s.foot_radius = mini_cheetah().config.foot_radius;
  s.terrain = ramp();
  s.margin = 2e-3;
  s.torque_speed.fill(model::TorqueSpeedLine{40.0, 80.0});
  return s;
}

void check_set(const KnotConstraints& c, Point& point) {
  auto data = c.create_data(&point.shared);
  const ocp::DerivativeCheck check = ocp::check_constraint_jacobian(
      c.terms(), *data, *point.state, point.x, point.u, point.update());
  EXPECT_LT(check.worst_rel(), 2e-5) << "x " << check.x.abs << ", u " << check.u.abs;
  EXPECT_EQ(data->g.size(), c.size());
}

TEST(KnotConstraintSet, RunningKnotRegistersItsTermsByName) {
  const auto feet = mini_cheetah().foot_frames;
  const KnotConstraintSettings s =
      knot_settings(KnotConstraintKind::Running, kFrFlHl, {false, true, false, false});
  const KnotConstraints c(shared_model(), feet, s);
  EXPECT_EQ(term_names(c), (std::vector<std::string>{"friction", "clearance", "foothold",
                                                     "stance_speed", "joint_position",
                                                     "joint_velocity", "torque", "torque_speed"}));
  EXPECT_EQ(c.groups()[1].size, 1);  // HR, the one swing foot
  EXPECT_EQ(c.groups()[2].kind, ConstraintKind::Proximal);
  // HR lifting off at this knot: its state ends the stance, no clearance row, no term.
  KnotConstraintSettings lifting = s;
  lifting.liftoff = {false, false, true, false};
  EXPECT_EQ(KnotConstraints(shared_model(), feet, lifting).terms().find("clearance"), -1);
  Point point(Source::Running, kFrFlHl, 37);
  check_set(c, point);
  // Caps on two stance legs (and one on the swing leg HR, which has no force): one
  // liftoff_ramp row each, after the friction rows.
  KnotConstraintSettings capped = s;
  capped.liftoff_force_cap = {30.0, kNoCap, 10.0, 60.0};
  const KnotConstraints with_caps(shared_model(), feet, capped);
  EXPECT_EQ(term_names(with_caps)[1], "liftoff_ramp");
  EXPECT_EQ(with_caps.groups()[1].size, 2);
  check_set(with_caps, point);
  // A force step with neighbours for FR (before) and HL (after): six rows each, after the
  // lift-off rows.
  KnotConstraintSettings stepped = capped;
  stepped.force_step = 4.0;
  stepped.force_step_previous = {true, false, false, false};
  stepped.force_step_next = {false, false, false, true};
  const KnotConstraints with_steps(shared_model(), feet, stepped);
  EXPECT_EQ(term_names(with_steps)[2], "force_step");
  EXPECT_EQ(with_steps.groups()[2].size, 12);
  check_set(with_steps, point);
}

// The rows against the forces themselves: +-(f - f_neighbour)_i / (m g) - step / (m g), per axis,
// for each leg and neighbour in order (FR before, FL after, HL before, HL after).
TEST(ForceStepConstraint, RowsAreTheForceChangeBeyondTheStep) {
  Point point(Source::Running, kFrFlHl, 53);
  point.refresh(point.x, point.u, false);
  const double step = 3.0, w = body_weight();
  const ForceStepConstraint term(2 * shared_model()->nv, shared_model()->nv - 6, kFrFlHl,
                                 {true, false, false, true}, {false, true, false, true}, step, w);
  ASSERT_EQ(term.nr(), 24);
  auto data = term.create_data(&point.shared);
  term.calc(*data, point.x, point.u);
  const std::array<std::pair<int, const Vec3*>, 4> expected{
      std::pair{0, &point.previous_forces[0]}, std::pair{1, &point.next_forces[1]},
      std::pair{2, &point.previous_forces[2]}, std::pair{2, &point.next_forces[2]}};
  int row = 0;
  for (const auto& [block, neighbour] : expected) {
    const Vec3 change = point.lambda.segment<3>(3 * block) - *neighbour;
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(data->r[row++], (change[axis] - step) / w, 1e-12) << row;
      EXPECT_NEAR(data->r[row++], (-change[axis] - step) / w, 1e-12) << row;
    }
  }
  // A neighbour force list that does not match the contacts is one clear error.
  point.shared.next_forces = std::span<const Vec3>(point.next_forces).first(1);
  EXPECT_THROW(term.calc(*data, point.x, point.u), Error);
  EXPECT_THROW(ForceStepConstraint(2 * shared_model()->nv, shared_model()->nv - 6, kFrFlHl,
                                   {true, false, false, false}, {}, -1.0, w),
               Error);
}

// The rows against the contact forces themselves: (n . f - cap) / (m g) for each capped leg.
TEST(LiftoffRampConstraint, RowsAreTheNormalForceAboveItsCap) {
  Point point(Source::Running, kFrFlHl, 47);
  point.refresh(point.x, point.u, false);
  const std::array<double, kNumLegs> caps{5.0, kNoCap, kNoCap, 12.0};
  const auto normals = tilted_normals();
  const LiftoffRampConstraint term(2 * shared_model()->nv, shared_model()->nv - 6, kFrFlHl, normals,
                                   caps, body_weight());
  ASSERT_EQ(term.nr(), 2);
  auto data = term.create_data(&point.shared);
  term.calc(*data, point.x, point.u);
  // lambda holds FR, FL, HL in leg order: FR is block 0, HL block 2.
  const Vec3 fr = point.lambda.segment<3>(0), hl = point.lambda.segment<3>(6);
  EXPECT_NEAR(data->r[0], (normals[0].dot(fr) - 5.0) / body_weight(), 1e-12);
  EXPECT_NEAR(data->r[1], (normals[3].dot(hl) - 12.0) / body_weight(), 1e-12);
  EXPECT_THROW(LiftoffRampConstraint(2 * shared_model()->nv, shared_model()->nv - 6, kFrFlHl,
                                     normals, {-1.0, kNoCap, kNoCap, kNoCap}, body_weight()),
               Error);
  EXPECT_THROW(
      LiftoffRampConstraint(2 * shared_model()->nv, shared_model()->nv - 6, kFrFlHl, normals,
                            {std::nan(""), kNoCap, kNoCap, kNoCap}, body_weight()),
      Error);
}

TEST(KnotConstraintSet, ImpactAndTerminalKnotsRegisterTheirTerms) {
  const auto feet = mini_cheetah().foot_frames;
  const KnotConstraints impact(shared_model(), feet,
                               knot_settings(KnotConstraintKind::Impact, kAll, kFrHl));
  EXPECT_EQ(term_names(impact), (std::vector<std::string>{"impulse_friction", "touchdown",
                                                          "joint_position", "joint_velocity"}));
  Point at_impact(Source::Impact, kAll, 41);
  check_set(impact, at_impact);

  KnotConstraintSettings st = knot_settings(KnotConstraintKind::Terminal, kFrHl);
  st.final_orientation = motion::quaternion_from_rpy(Vec3(0.0, 0.0, 1.0));
  const KnotConstraints terminal(shared_model(), feet, st);
  EXPECT_EQ(term_names(terminal),
            (std::vector<std::string>{"clearance", "stance_speed", "final_orientation",
                                      "joint_position", "joint_velocity"}));
  Point at_end(Source::Terminal, kFrHl, 43);
  check_set(terminal, at_end);
}

}  // namespace
}  // namespace mato::wholebody
