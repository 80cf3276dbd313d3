// The whole-body problem builder, the reference checks, the initial state and the warm start,
// and bad input at the whole-body level.
#include <gtest/gtest.h>

#include "jump_reference.hpp"
#include "mato/core/error.hpp"
#include "mato/model/algorithms.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/wholebody/warm_start.hpp"
#include "mato/wholebody/wholebody_solver.hpp"
#include "test_support.hpp"

namespace mato::wholebody {
namespace {

const motion::MotionSpec& twisting_jump() {
  static const motion::MotionSpec spec = motion::load_motion_spec(
      MATO_DEPLOY_DIR "/motions/twisting_jump.yaml", MATO_DEPLOY_DIR "/robots");
  return spec;
}

const CentroidalReference& jump_reference() {
  static const CentroidalReference ref =
      test::twisting_jump_reference(test::mini_cheetah(), twisting_jump());
  return ref;
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(WholeBodyProblem, NodesFollowTheContactSchedule) {
  const model::Robot& robot = test::mini_cheetah();
  const WholeBodyProblem p(robot, twisting_jump(), jump_reference(),
                           initial_state(robot, twisting_jump()));
  // 100 knot intervals and one touchdown at t = 0.7 s.
  EXPECT_EQ(p.knot_count(), 101);
  EXPECT_EQ(p.problem().horizon(), 101);
  int impulses = 0;
  for (const NodeInfo& n : p.nodes()) {
    if (n.kind == NodeKind::Impulse) {
      ++impulses;
      EXPECT_EQ(n.knot, 70);
      EXPECT_EQ(motion::count(n.contacts), 4);
    } else if (n.knot < 30 || n.knot >= 70) {
      EXPECT_EQ(n.kind, NodeKind::Contact) << "knot " << n.knot;
    } else {
      EXPECT_EQ(n.kind, NodeKind::Flight) << "knot " << n.knot;
    }
  }
  EXPECT_EQ(impulses, 1);
  EXPECT_EQ(p.state_index(69), 69);
  EXPECT_EQ(p.state_index(70), 71);  // after the impulse node
  EXPECT_EQ(p.impulse_node(70), 70);
  EXPECT_EQ(p.impulse_node(69), std::nullopt);
  EXPECT_EQ(p.step_node(70), 71);
  EXPECT_EQ(p.step_node(100), std::nullopt);
  EXPECT_EQ(p.state_index(100), 101);
  EXPECT_EQ(p.problem().running(70).name(), "impulse FR+FL+HR+HL");
  EXPECT_EQ(p.problem().running(30).name(), "flight");
  EXPECT_EQ(p.problem().running(0).name(), "contact FR+FL+HR+HL");

  WholeBodyProblemSettings no_impacts;
  no_impacts.impact_nodes = false;
  const WholeBodyProblem q(robot, twisting_jump(), jump_reference(),
                           initial_state(robot, twisting_jump()), no_impacts);
  EXPECT_EQ(q.problem().horizon(), 100);
}

// liftoff_force_rate caps each stance foot's normal force by rate x the time to its lift-off:
// the twisting jump lifts off at knot 30, so knot 29's step gets 50 N and knot 26's 200 N at
// 5 kN/s; the stance after the landing lasts to the end and has no caps.
TEST(WholeBodyProblem, LiftoffRampCapsFollowTheTimeToLiftoff) {
  const model::Robot& robot = test::mini_cheetah();
  WholeBodyProblemSettings settings;
  settings.liftoff_force_rate = 5000.0;
  const WholeBodyProblem p(robot, twisting_jump(), jump_reference(),
                           initial_state(robot, twisting_jump()), settings);
  const auto caps_at = [&](int knot) {
    const auto* node =
        dynamic_cast<const ContactActionModel*>(&p.problem().running(*p.step_node(knot)));
    EXPECT_NE(node, nullptr) << "knot " << knot;
    return node ? node->constraints()->settings().liftoff_force_cap
                : std::array<double, kNumLegs>{};
  };
  for (double cap : caps_at(29)) EXPECT_NEAR(cap, 50.0, 1e-9);
  for (double cap : caps_at(26)) EXPECT_NEAR(cap, 200.0, 1e-9);
  for (double cap : caps_at(80)) EXPECT_EQ(cap, kNoCap);
  const auto* late =
      dynamic_cast<const ContactActionModel*>(&p.problem().running(*p.step_node(80)));
  ASSERT_NE(late, nullptr);
  EXPECT_EQ(late->constraints()->terms().find("liftoff_ramp"), -1);
  WholeBodyProblemSettings negative;
  negative.liftoff_force_rate = -1.0;
  const std::string e = error_of([&] {
    WholeBodyProblem(robot, twisting_jump(), jump_reference(),
                     initial_state(robot, twisting_jump()), negative);
  });
  EXPECT_NE(e.find("liftoff_force_rate"), std::string::npos) << e;
  // Off by default: no caps anywhere.
  const WholeBodyProblem off(robot, twisting_jump(), jump_reference(),
                             initial_state(robot, twisting_jump()));
  const auto* first = dynamic_cast<const ContactActionModel*>(&off.problem().running(29));
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->constraints()->terms().find("liftoff_ramp"), -1);
}

// force_rate bounds each stance force's change against the knots before and after in the same
// stance (force_step rows), never across a touchdown or into the lift-off (the liftoff_ramp rows
// take the lift-off end at the same rate); the neighbours are the iterate's stance forces.
TEST(WholeBodyProblem, ForceStepRowsLinkNeighbouringKnotsOfOneStance) {
  const model::Robot& robot = test::mini_cheetah();
  motion::MotionSpec spec = twisting_jump();
  spec.options.force_rate = 4000.0;
  WholeBodyProblem p(robot, spec, jump_reference(), initial_state(robot, spec));
  EXPECT_EQ(p.force_rate(), 4000.0);
  const auto node_at = [&](int knot) {
    return dynamic_cast<const ContactActionModel*>(&p.problem().running(*p.step_node(knot)));
  };
  int landing = 31;
  while (motion::count(spec.contacts_at_knot(landing)) == 0) ++landing;
  const motion::ContactSet all{true, true, true, true}, none{};
  const auto& first = node_at(0)->constraints()->settings();
  EXPECT_EQ(first.force_step_previous, none);
  EXPECT_EQ(first.force_step_next, all);
  EXPECT_NEAR(first.force_step, 40.0, 1e-9);                  // 4 kN/s x 0.01 s
  const auto& last = node_at(29)->constraints()->settings();  // lift-off at knot 30
  EXPECT_EQ(last.force_step_previous, all);
  EXPECT_EQ(last.force_step_next, none);
  for (double cap : last.liftoff_force_cap) EXPECT_NEAR(cap, 40.0, 1e-9);
  const auto& landed = node_at(landing)->constraints()->settings();
  EXPECT_EQ(landed.force_step_previous, none);
  EXPECT_EQ(landed.force_step_next, all);
  EXPECT_EQ(node_at(landing + 1)->constraints()->settings().force_step_previous, all);
  ASSERT_GE(node_at(10)->constraints()->terms().find("force_step"), 0);

  // Before any iterate: CEN's forces at the neighbouring knots.
  const auto& before = node_at(10)->contacts().previous_forces;
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(before[static_cast<std::size_t>(c)], Vec3(jump_reference().knots[9].forces.col(c)));
  }
  // Held at a guess whose torques differ per node, each node's neighbours are the forces its
  // neighbouring knots compute (in xs at the running node of that knot, after an impulse).
  ocp::InitialGuess guess = standing_guess(p);
  for (std::size_t t = 0; t < guess.us.size(); ++t) {
    guess.us[t] += VecX::LinSpaced(guess.us[t].size(), -1.0, 1.0) * (0.05 * static_cast<double>(t));
  }
  p.hold_feet_at_touchdown(guess.xs);
  p.hold_neighbour_forces(guess.xs, guess.us);
  EXPECT_LT(p.neighbour_force_offset(guess.xs, guess.us), 1e-9);
  model::Data pin(p.model(), kNumLegs);
  const auto forces_at = [&](int knot) {
    const auto s = static_cast<std::size_t>(*p.step_node(knot));
    return node_at(knot)->contact_forces(pin, guess.xs[s], guess.us[s]);
  };
  const VecX f9 = forces_at(9), f11 = forces_at(11), f_landed = forces_at(landing);
  EXPECT_GT((f9 - f11).norm(), 1e-3);  // a mix-up of the neighbours would show
  for (int c = 0; c < 4; ++c) {
    const auto i = static_cast<std::size_t>(c);
    EXPECT_LT((node_at(10)->contacts().previous_forces[i] - f9.segment<3>(3 * c)).norm(), 1e-9);
    EXPECT_LT((node_at(10)->contacts().next_forces[i] - f11.segment<3>(3 * c)).norm(), 1e-9);
    EXPECT_LT(
        (node_at(landing + 1)->contacts().previous_forces[i] - f_landed.segment<3>(3 * c)).norm(),
        1e-9);
    EXPECT_EQ(node_at(landing)->contacts().previous_forces[i], Vec3::Zero());  // no neighbour
  }
  // The anchors, neighbour forces included, go out and come back.
  const auto held = p.anchors();
  EXPECT_EQ(held.front().size(), 12u);  // 4 feet: anchor, previous, next
  p.restore_anchors(held);
  EXPECT_EQ(p.anchors(), held);

  spec.options.force_rate = -5.0;
  const std::string e = error_of(
      [&] { WholeBodyProblem(robot, spec, jump_reference(), initial_state(robot, spec)); });
  EXPECT_NE(e.find("force_rate"), std::string::npos) << e;
}

TEST(CentroidalReference, BadKnotsAreNamed) {
  const motion::MotionSpec& spec = twisting_jump();
  CentroidalReference r = jump_reference();
  EXPECT_NO_THROW(check_reference(r, spec));

  CentroidalReference short_ref = r;
  short_ref.knots.pop_back();
  EXPECT_NE(error_of([&] { check_reference(short_ref, spec); }).find("100 knots"),
            std::string::npos);

  CentroidalReference bad = r;
  bad.knots[30].contacts = {true, true, true, true};
  std::string e = error_of([&] { check_reference(bad, spec); });
  EXPECT_NE(e.find("knot 30"), std::string::npos) << e;
  EXPECT_NE(e.find("contacts"), std::string::npos) << e;

  bad = r;
  bad.knots[5].com.y() = std::nan("");
  e = error_of([&] { check_reference(bad, spec); });
  EXPECT_NE(e.find("knot 5"), std::string::npos) << e;
  EXPECT_NE(e.find("com"), std::string::npos) << e;

  bad = r;
  bad.knots[40].forces(2, 1) = 10.0;
  e = error_of([&] { check_reference(bad, spec); });
  EXPECT_NE(e.find("swing leg FL"), std::string::npos) << e;

  bad = r;
  bad.knots[7].orientation.coeffs() *= 2.0;
  e = error_of([&] { check_reference(bad, spec); });
  EXPECT_NE(e.find("orientation"), std::string::npos) << e;

  bad = r;
  bad.knots[3].time += 0.001;
  e = error_of([&] { check_reference(bad, spec); });
  EXPECT_NE(e.find("knot 3"), std::string::npos) << e;
}

// The spec's tracking weights replace the planner's (only the terms it names), and they reach the
// knot costs: the spec's override and the same weights given as settings cost the same on the
// same trajectory, and differ from the planner's weights.
TEST(WholeBodyProblem, TheSpecsTrackingWeightsReachTheKnotCosts) {
  const model::Robot& robot = test::mini_cheetah();
  motion::MotionSpec spec = twisting_jump();
  spec.options.wholebody_tracking[motion::TrackingTerm::FeetSwing] = 7e3;
  spec.options.wholebody_tracking[motion::TrackingTerm::AngularMomentum] = 3e2;
  spec.options.wholebody_tracking[motion::TrackingTerm::FeetStance] = 0.0;
  const VecX x0 = initial_state(robot, spec);
  const WholeBodyProblem from_spec(robot, spec, jump_reference(), x0);
  const CostWeights defaults;
  const CostWeights& w = from_spec.settings().weights;
  EXPECT_EQ(w.feet_swing, 7e3);
  EXPECT_EQ(w.momentum, (Vec6() << defaults.momentum.head<3>(), 3e2, 3e2, 3e2).finished());
  EXPECT_EQ(w.feet_stance, 0.0);
  EXPECT_EQ(w.feet_touchdown, 0.0);
  EXPECT_EQ(w.com, defaults.com);
  EXPECT_EQ(w.base_orientation, defaults.base_orientation);

  WholeBodyProblemSettings by_hand;
  by_hand.weights.feet_swing = 7e3;
  by_hand.weights.momentum.tail<3>().setConstant(3e2);
  by_hand.weights.feet_stance = by_hand.weights.feet_touchdown = 0.0;
  const WholeBodyProblem from_settings(robot, twisting_jump(), jump_reference(), x0, by_hand);
  const WholeBodyProblem planner(robot, twisting_jump(), jump_reference(), x0);

  const ocp::InitialGuess guess = warm_start(planner);
  auto cost = [&](const WholeBodyProblem& p) {
    ocp::ProblemData data(p.problem());
    ocp::SerialExecutor serial;
    return p.problem().calc(data, guess.xs, guess.us, serial);
  };
  EXPECT_NEAR(cost(from_spec), cost(from_settings), 1e-12 * cost(from_settings));
  EXPECT_GT(std::abs(cost(from_spec) - cost(planner)), 1e-3 * cost(planner));
}

TEST(WholeBodyProblem, RefusesATrackingWeightThatIsNotAWeight) {
  const model::Robot& robot = test::mini_cheetah();
  motion::MotionSpec spec = twisting_jump();  // built in code: no YAML or message check on the way
  spec.options.wholebody_tracking[motion::TrackingTerm::Com] = -1.0;
  std::string e = error_of(
      [&] { WholeBodyProblem(robot, spec, jump_reference(), initial_state(robot, spec)); });
  EXPECT_NE(e.find("'com' is -1"), std::string::npos) << e;
  spec.options.wholebody_tracking[motion::TrackingTerm::Com] = std::nan("");
  e = error_of(
      [&] { WholeBodyProblem(robot, spec, jump_reference(), initial_state(robot, spec)); });
  EXPECT_NE(e.find("'com' is nan"), std::string::npos) << e;
}

TEST(WholeBodyProblem, RefusesGainsThatOvershoot) {
  const model::Robot& robot = test::mini_cheetah();
  WholeBodyProblemSettings settings;
  settings.contact.baumgarte_velocity = 300.0;  // kd dt = 3
  const std::string e = error_of([&] {
    WholeBodyProblem(robot, twisting_jump(), jump_reference(),
                     initial_state(robot, twisting_jump()), settings);
  });
  EXPECT_NE(e.find("baumgarte_velocity"), std::string::npos) << e;
}

TEST(InitialState, PutsTheFeetOnTheSpecsFootholds) {
  const model::Robot& robot = test::mini_cheetah();
  const motion::MotionSpec& spec = twisting_jump();
  const VecX x0 = initial_state(robot, spec);
  const model::Model& m = robot.model;
  EXPECT_LT((x0.head<3>() - *spec.initial.position).norm(), 1e-12);
  EXPECT_LT(x0.tail(m.nv).norm(), 1e-12);
  model::Data data(m);
  model::forward_kinematics(m, data, x0.head(m.nq));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 hold = spec.initial.feet->col(leg);
    const Vec3 centre = hold + Vec3(0, 0, robot.config.foot_radius);
    EXPECT_LT((model::frame_placement(m, data, robot.foot_frames[leg]).translation - centre).norm(),
              1e-5)
        << "leg " << leg;
  }
}

// A foot that starts in swing starts where the spec's foothold has it, in the air (the canter's
// FR 5 cm and FL 6 cm up), not dropped onto the terrain below it.
TEST(InitialState, KeepsTheSwingFeetInTheAir) {
  const model::Robot& robot = test::mini_cheetah();
  const motion::MotionSpec spec =
      motion::load_motion_spec(MATO_DEPLOY_DIR "/motions/canter.yaml", MATO_DEPLOY_DIR "/robots");
  const VecX x0 = initial_state(robot, spec);
  const model::Model& m = robot.model;
  model::Data data(m);
  model::forward_kinematics(m, data, x0.head(m.nq));
  const motion::ContactSet contacts = spec.contacts_at_knot(0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 hold = spec.initial.feet->col(leg);
    if (!contacts[static_cast<std::size_t>(leg)]) {
      ASSERT_GT(hold.z(), 0.04) << "leg " << leg;
    }
    const Vec3 centre = hold + Vec3(0, 0, robot.config.foot_radius);
    EXPECT_LT((model::frame_placement(m, data, robot.foot_frames[leg]).translation - centre).norm(),
              1e-5)
        << "leg " << leg;
  }
}

// The canter starts at 1 m/s with HR and HL in stance and FR, FL in swing: the stance feet are
// at rest (their velocity from the kinematic recursion, not from the Jacobian the rates were
// solved with), the swing legs' joints do not move, and the base keeps the spec's velocity.
TEST(InitialState, HoldsTheStanceFeetStillUnderAMovingBase) {
  const model::Robot& robot = test::mini_cheetah();
  motion::MotionSpec spec =
      motion::load_motion_spec(MATO_DEPLOY_DIR "/motions/canter.yaml", MATO_DEPLOY_DIR "/robots");
  spec.initial.angular_velocity = Vec3(0.1, -0.2, 0.3);  // a turning base too
  const VecX x0 = initial_state(robot, spec);
  const model::Model& m = robot.model;
  const VecX q = x0.head(m.nq), v = x0.tail(m.nv);
  EXPECT_EQ(v.head<3>(), *spec.initial.linear_velocity);
  EXPECT_EQ(v.segment<3>(3), *spec.initial.angular_velocity);
  model::Data data(m);
  model::forward_kinematics(m, data, q, v);
  const motion::ContactSet contacts = spec.contacts_at_knot(0);
  ASSERT_EQ(motion::count(contacts), 2);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 foot_velocity = model::frame_velocity(m, data, robot.foot_frames[leg]).linear;
    const VecX leg_rates = v.segment<3>(6 + 3 * leg);
    if (contacts[static_cast<std::size_t>(leg)]) {
      EXPECT_LT(foot_velocity.norm(), 1e-9) << "stance leg " << leg;
      EXPECT_GT(leg_rates.norm(), 1.0) << "stance leg " << leg;  // the legs do sweep back
    } else {
      EXPECT_LT(leg_rates.norm(), 1e-12) << "swing leg " << leg;
      EXPECT_GT(foot_velocity.norm(), 0.9) << "swing leg " << leg;  // carried by the base
    }
  }
}

// A straight stance leg cannot move its foot along itself: a base rising at that start is named.
TEST(InitialState, RefusesAStanceLegThatCannotHoldItsFoot) {
  const model::Robot& robot = test::mini_cheetah();
  motion::MotionSpec spec =
      motion::load_motion_spec(MATO_DEPLOY_DIR "/motions/canter.yaml", MATO_DEPLOY_DIR "/robots");
  motion::JointVector joints =
      Eigen::Map<const motion::JointVector>(robot.config.standing_joints.data());
  joints[3 * 2 + 1] = 0.0;  // HR (in stance at t = 0): hip and knee straight, the leg hangs down
  joints[3 * 2 + 2] = 0.0;
  spec.initial.joints = joints;
  spec.initial.linear_velocity = Vec3(0.0, 0.0, 0.5);
  const std::string e = error_of([&] { initial_state(robot, spec); });
  EXPECT_NE(e.find("stance foot would slide"), std::string::npos) << e;
  spec.initial.linear_velocity = Vec3::Zero();  // at rest it is a valid start
  EXPECT_EQ(error_of([&] { initial_state(robot, spec); }), "");
}

TEST(WarmStart, FitsTheReferenceAndIsKinematicallyConsistent) {
  const model::Robot& robot = test::mini_cheetah();
  const WholeBodyProblem p(robot, twisting_jump(), jump_reference(),
                           initial_state(robot, twisting_jump()));
  WarmStartReport report;
  const ocp::InitialGuess guess = warm_start(p, {}, &report);
  std::cout << "warm start: " << report.iterations << " Ceres iterations, " << report.seconds
            << " s, CoM fit " << report.max_com_error << " m, stance feet fit "
            << report.max_feet_error << " m\n";
  EXPECT_LT(report.max_com_error, 0.02);
  EXPECT_LT(report.max_feet_error, 0.01);
  EXPECT_LT(report.final_cost, report.initial_cost);
  const model::Model& m = p.model();
  const double dt = twisting_jump().options.time_step;
  ASSERT_EQ(guess.xs.size(), 102u);
  EXPECT_EQ(guess.xs[0], p.problem().x0());
  // Semi-implicit Euler: q_{k+1} = integrate(q_k, v_{k+1}, dt) exactly (v_{k+1} before any impact).
  for (int k = 0; k + 1 < p.knot_count(); ++k) {
    const VecX& x = guess.xs[p.state_index(k)];
    const int next = p.impulse_node(k + 1) ? *p.impulse_node(k + 1) : p.state_index(k + 1);
    const VecX& y = guess.xs[next];
    const VecX q1 = model::integrate(m, x.head(m.nq), y.tail(m.nv), dt);
    EXPECT_LT(model::difference(m, y.head(m.nq), q1).norm(), 1e-9) << "knot " << k;
  }
  // After the touchdown the feet are at rest.
  const VecX& post = guess.xs[p.state_index(70)];
  model::Data data(m);
  model::forward_kinematics(m, data, post.head(m.nq));
  MatX J(3, m.nv);
  for (model::FrameIndex f : robot.foot_frames) {
    model::frame_point_jacobian(m, data, f, J);
    EXPECT_LT((J * post.tail(m.nv)).norm(), 1e-8);
  }
  for (std::size_t t = 0; t < guess.us.size(); ++t) {
    EXPECT_EQ(guess.us[t].size(), p.problem().running(static_cast<int>(t)).nu());
    EXPECT_TRUE(guess.us[t].allFinite());
  }
}

TEST(WholeBodyBadInput, UnevaluableGuessGivesAStatus) {
  const model::Robot& robot = test::mini_cheetah();
  const WholeBodyProblem p(robot, twisting_jump(), jump_reference(),
                           initial_state(robot, twisting_jump()));
  ocp::InitialGuess guess = standing_guess(p);
  guess.xs[40].segment<4>(3) *= 2.0;  // not a unit quaternion
  WholeBodyOptions options;
  const WholeBodySolution sol =
      solve_wholebody(robot, twisting_jump(), jump_reference(), options, guess);
  EXPECT_EQ(sol.solver.status, ocp::SolveStatus::InvalidInitialGuess);
  EXPECT_NE(sol.solver.message.find("quaternion"), std::string::npos) << sol.solver.message;

  ocp::InitialGuess wrong = standing_guess(p);
  wrong.us.pop_back();
  EXPECT_THROW(solve_wholebody(robot, twisting_jump(), jump_reference(), options, wrong), Error);
}

TEST(WholeBodyBadInput, AbsurdReferenceEndsWithAFiniteIterate) {
  // A reference the robot cannot follow: the CoM 1 m above the stand, spinning at 50 kg m^2/s.
  const model::Robot& robot = test::mini_cheetah();
  CentroidalReference ref = jump_reference();
  for (auto& k : ref.knots) {
    k.com.z() += 1.0;
    k.momentum[5] = 50.0;
  }
  WholeBodyOptions options;
  options.guess = GuessKind::Standing;
  options.fddp.max_iterations = 15;
  const WholeBodySolution sol = solve_wholebody(robot, twisting_jump(), ref, options);
  EXPECT_NE(sol.solver.status, ocp::SolveStatus::Converged);
  EXPECT_NE(sol.solver.status, ocp::SolveStatus::InvalidInitialGuess);
  EXPECT_TRUE(std::isfinite(sol.solver.cost));
  for (const auto& x : sol.solver.xs) EXPECT_TRUE(x.allFinite());
  EXPECT_LE(sol.solver.iterations, 15);
}

}  // namespace
}  // namespace mato::wholebody
