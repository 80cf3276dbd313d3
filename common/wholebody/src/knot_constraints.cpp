#include "mato/wholebody/knot_constraints.hpp"

#include <cmath>

#include "mato/core/error.hpp"
#include "mato/wholebody/clearance_constraint.hpp"
#include "mato/wholebody/final_orientation_constraint.hpp"
#include "mato/wholebody/foothold_constraint.hpp"
#include "mato/wholebody/force_step_constraint.hpp"
#include "mato/wholebody/friction_constraint.hpp"
#include "mato/wholebody/joint_bounds.hpp"
#include "mato/wholebody/liftoff_ramp_constraint.hpp"
#include "mato/wholebody/stance_speed_constraint.hpp"
#include "mato/wholebody/torque_speed_constraint.hpp"
#include "mato/wholebody/touchdown_constraint.hpp"

namespace mato::wholebody {

namespace {

// Legs in `a` and not in `b`.
motion::ContactSet minus(const motion::ContactSet& a, const motion::ContactSet& b) {
  motion::ContactSet out{};
  for (std::size_t leg = 0; leg < out.size(); ++leg) out[leg] = a[leg] && !b[leg];
  return out;
}

motion::ContactSet complement(const motion::ContactSet& a) {
  return minus(motion::ContactSet{true, true, true, true}, a);
}

}  // namespace

KnotConstraints::KnotConstraints(std::shared_ptr<const model::Model> model,
                                 std::array<model::FrameIndex, kNumLegs> feet,
                                 KnotConstraintSettings settings)
    : model_(std::move(model)), feet_(feet), settings_(std::move(settings)),
      set_(model_ ? 2 * model_->nv : 0,
           model_ && settings_.kind == KnotConstraintKind::Running ? model_->nv - 6 : 0,
           settings_.margin) {
  ensure(model_ != nullptr, "KnotConstraints: model must not be null");
  ensure(settings_.friction > 0.0 && std::isfinite(settings_.friction),
         "KnotConstraints: friction coefficient must be positive, got {}", settings_.friction);
  ensure(settings_.body_weight > 0.0, "KnotConstraints: body weight must be positive");
  ensure(settings_.time_step > 0.0, "KnotConstraints: time step must be positive");
  const KnotConstraintSettings& s = settings_;
  const int ndx = set_.ndx(), nu = set_.nu();
  // A term with no rows at this knot is not registered.
  auto add = [&](const char* name, std::shared_ptr<const ocp::Residual> term, ConstraintKind kind) {
    if (term->nr() > 0) set_.add(name, std::move(term), kind);
  };
  auto clearance = [&](const motion::ContactSet& legs) {
    add("clearance",
        std::make_shared<ClearanceConstraint>(model_, feet_, nu, legs, s.terrain, s.foot_radius,
                                              s.clearance),
        ConstraintKind::Inequality);
  };
  auto stance_speed = [&] {
    if (s.stance_speed > 0.0) {
      add("stance_speed",
          std::make_shared<StanceSpeedConstraint>(model_, feet_, nu, s.contacts, s.stance_speed),
          ConstraintKind::Inequality);
    }
  };
  switch (s.kind) {
    case KnotConstraintKind::Running:
      add("friction",
          std::make_shared<FrictionConstraint>(ndx, nu, s.contacts, s.normals, s.friction,
                                               s.body_weight),
          ConstraintKind::Inequality);
      add("liftoff_ramp",
          std::make_shared<LiftoffRampConstraint>(ndx, nu, s.contacts, s.normals,
                                                  s.liftoff_force_cap, s.body_weight),
          ConstraintKind::Inequality);
      if (std::isfinite(s.force_step)) {
        add("force_step",
            std::make_shared<ForceStepConstraint>(ndx, nu, s.contacts, s.force_step_previous,
                                                  s.force_step_next, s.force_step, s.body_weight),
            ConstraintKind::Inequality);
      }
      // Not at a leg's lift-off knot, whose state ends the stance.
      if (s.terrain) clearance(minus(complement(s.contacts), s.liftoff));
      add("foothold",
          std::make_shared<FootholdConstraint>(model_, feet_, nu, s.contacts, s.landing),
          ConstraintKind::Proximal);
      stance_speed();
      break;
    case KnotConstraintKind::Impact:
      add("impulse_friction",
          std::make_shared<FrictionConstraint>(ndx, nu, s.contacts, s.normals, s.friction,
                                               s.body_weight * s.time_step),
          ConstraintKind::Inequality);
      if (s.terrain) {
        add("touchdown",
            std::make_shared<TouchdownConstraint>(model_, feet_, nu, s.landing, s.terrain,
                                                  s.foot_radius),
            ConstraintKind::Equality);
      }
      break;
    case KnotConstraintKind::Terminal:
      // The last state ends the plan: its swing feet above the terrain, its stance feet at rest.
      if (s.terrain) clearance(complement(s.contacts));
      stance_speed();
      if (s.final_orientation) {
        add("final_orientation",
            std::make_shared<FinalOrientationConstraint>(ndx, nu, *s.final_orientation),
            ConstraintKind::Equality);
      }
      break;
  }
  add("joint_position", joint_position_bounds(*model_, nu), ConstraintKind::Inequality);
  add("joint_velocity", joint_velocity_bounds(*model_, nu), ConstraintKind::Inequality);
  if (s.kind == KnotConstraintKind::Running) {
    add("torque", torque_bounds(*model_), ConstraintKind::Inequality);
    add("torque_speed", std::make_shared<TorqueSpeedConstraint>(model_, s.torque_speed),
        ConstraintKind::Inequality);
  }
}

std::unique_ptr<ocp::ConstraintSetData> KnotConstraints::create_data(KnotShared* shared) const {
  return std::make_unique<ocp::ConstraintSetData>(set_.create_data(shared));
}

void KnotConstraints::evaluate(ocp::ConstraintSetData& work, const ConstVecRef& x,
                               const ConstVecRef& u) const {
  set_.calc(work, x, u);
}

void KnotConstraints::evaluate_diff(ocp::ConstraintSetData& work, const ConstVecRef& x,
                                    const ConstVecRef& u) const {
  set_.calc_diff(work, x, u);
}

double KnotConstraints::penalty_value(const ocp::ConstraintSetData& work) const {
  return set_.penalty_value(work);
}

void KnotConstraints::add_penalty_derivatives(const ocp::ConstraintSetData& work,
                                              ocp::ActionData& out) const {
  set_.add_penalty_derivatives(work, out);
}

std::vector<double> KnotConstraints::violations(const ocp::ConstraintSetData& work) const {
  return set_.violations(work);
}

void KnotConstraints::update_multipliers(const ocp::ConstraintSetData& work) const {
  set_.update_multipliers(work);
}

}  // namespace mato::wholebody
