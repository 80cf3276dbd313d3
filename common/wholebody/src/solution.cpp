#include "mato/wholebody/solution.hpp"

#include "mato/core/error.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::wholebody {

namespace {

motion::LegVectors per_leg(const VecX& stacked, const std::vector<int>& legs) {
  motion::LegVectors out = motion::LegVectors::Zero();
  for (std::size_t c = 0; c < legs.size(); ++c) {
    out.col(legs[c]) = stacked.segment<3>(3 * static_cast<Eigen::Index>(c));
  }
  return out;
}

}  // namespace

WholeBodySolution extract_solution(const WholeBodyProblem& wbp, ocp::SolveResult result) {
  const ocp::ShootingProblem& problem = wbp.problem();
  ensure(static_cast<int>(result.xs.size()) == problem.horizon() + 1 &&
             static_cast<int>(result.us.size()) == problem.horizon(),
         "extract_solution: the result does not match the problem's horizon");
  ocp::ProblemData data(problem);
  ocp::SerialExecutor serial;
  bool evaluated = true;  // false only for a guess that cannot be evaluated
  try {
    problem.calc(data, result.xs, result.us, serial);
  } catch (const std::exception&) {
    evaluated = false;
  }

  const model::Model& m = wbp.model();
  model::Data pin(m);
  WholeBodySolution solution;
  const int n = wbp.knot_count();
  solution.knots.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    WholeBodyKnot& knot = solution.knots[static_cast<std::size_t>(k)];
    const VecX& x = result.xs[static_cast<std::size_t>(wbp.state_index(k))];
    knot.time = wbp.spec().knot_time(k);
    knot.q = x.head(m.nq);
    knot.v = x.tail(m.nv);
    knot.contacts = wbp.spec().contacts_at_knot(k);
    if (const auto node = wbp.step_node(k)) {
      const auto& action = static_cast<const ContactActionModel&>(problem.running(*node));
      const auto& d = static_cast<const WholeBodyData&>(*data.running[*node]);
      knot.tau = result.us[static_cast<std::size_t>(*node)];
      if (evaluated) knot.forces = per_leg(d.lambda, action.contacts().legs);
      for (std::size_t c = 0; c < action.contacts().anchors.size(); ++c) {
        knot.anchors.col(action.contacts().legs[c]) = action.contacts().anchors[c];
      }
    } else {
      knot.tau = k > 0 ? solution.knots[k - 1].tau : VecX::Zero(m.nv - 6);
      knot.forces = k > 0 ? solution.knots[k - 1].forces : motion::LegVectors::Zero();
    }
    if (const auto node = wbp.impulse_node(k)) {
      const auto& action = static_cast<const ImpulseActionModel&>(problem.running(*node));
      const auto& d = static_cast<const WholeBodyData&>(*data.running[*node]);
      knot.v_before_impact = result.xs[static_cast<std::size_t>(*node)].tail(m.nv);
      if (evaluated) knot.impulses = per_leg(d.lambda, action.contacts().legs);
    }
    if (!evaluated) continue;  // an unevaluable guess: only the raw state and torques
    model::centroidal_momentum(m, pin, knot.q, knot.v);
    knot.com = pin.com;
    knot.h = pin.hg;
    knot.inertia = pin.Icrb;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      knot.feet.col(leg) = model::frame_placement(m, pin, wbp.foot_frames()[leg]).translation;
    }
  }
  solution.solver = std::move(result);
  return solution;
}

motion::Trajectory to_trajectory(const WholeBodySolution& solution, const std::string& robot,
                                 const std::string& motion_name) {
  motion::Trajectory trajectory;
  trajectory.robot = robot;
  trajectory.motion = motion_name;
  trajectory.knots.reserve(solution.knots.size());
  for (const WholeBodyKnot& k : solution.knots) {
    ensure(k.q.size() == motion::kConfigSize && k.v.size() == motion::kVelocitySize &&
               k.tau.size() == kNumJoints,
           "to_trajectory: knot at t = {} s does not have the quadruped's sizes", k.time);
    motion::TrajectoryKnot t;
    t.time = k.time;
    t.q = k.q;
    t.v = k.v;
    t.tau = k.tau;
    t.forces = k.forces;
    t.h = k.h;
    t.com = k.com;
    t.feet = k.feet;
    t.contacts = k.contacts;
    trajectory.knots.push_back(t);
  }
  return trajectory;
}

}  // namespace mato::wholebody
