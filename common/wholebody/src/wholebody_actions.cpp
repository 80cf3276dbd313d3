#include "mato/wholebody/wholebody_actions.hpp"

#include <span>

#include "mato/core/error.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/derivatives.hpp"
#include "mato/model/forward_dynamics.hpp"
#include "mato/motion/legs.hpp"
#include "mato/wholebody/flight_step.hpp"
#include "mato/wholebody/semi_implicit_euler.hpp"

namespace mato::wholebody {

namespace {

std::string legs_name(const StanceFeet& feet) {
  if (feet.legs.empty()) return "none";
  std::string s;
  for (int leg : feet.legs) {
    if (!s.empty()) s += "+";
    s += motion::leg_name(leg);
  }
  return s;
}

void check_feet(const StanceFeet& feet, const char* what) {
  ensure(feet.legs.size() == feet.frames.size(), "{}: {} legs but {} contact frames", what,
         feet.legs.size(), feet.frames.size());
  ensure(feet.anchors.empty() || feet.anchors.size() == feet.frames.size(),
         "{}: {} anchors for {} contacts", what, feet.anchors.size(), feet.frames.size());
}

WholeBodyData& cast(ocp::ActionData& data) { return static_cast<WholeBodyData&>(data); }

std::shared_ptr<const Integrator> default_integrator(const StanceFeet& contacts,
                                                     const ContactSettings& settings) {
  if (contacts.legs.empty() && settings.momentum_conserving_flight) {
    return std::make_shared<MomentumConservingStep>();
  }
  return std::make_shared<SemiImplicitEuler>();
}

void make_constraint_work(WholeBodyData& d, const std::optional<KnotConstraints>& constraints) {
  // The constraint terms read the knot's shared data, which the cost's evaluation fills.
  if (constraints) d.constraint_work = constraints->create_data(d.cost_work->shared.get());
}

// Points the shared data at the stance feet's anchors and neighbour forces (none: not a running
// node).
void share_feet(KnotShared& shared, const StanceFeet* feet) {
  shared.anchors = feet ? std::span<const Vec3>(feet->anchors) : std::span<const Vec3>();
  shared.previous_forces =
      feet ? std::span<const Vec3>(feet->previous_forces) : std::span<const Vec3>();
  shared.next_forces = feet ? std::span<const Vec3>(feet->next_forces) : std::span<const Vec3>();
}

// The augmented-Lagrangian term of the knot's constraints at the point of the last cost value
// (whose evaluation computed the knot's kinematics into the shared data).
double constraint_cost(WholeBodyData& d, const std::optional<KnotConstraints>& constraints,
                       const ConstVecRef& x, const ConstVecRef& u,
                       const StanceFeet* feet = nullptr) {
  if (!constraints) return 0.0;
  KnotShared& shared = *d.cost_work->shared;
  share_feet(shared, feet);
  shared.contact_dv_dq = nullptr;
  constraints->evaluate(*d.constraint_work, x, u);
  return constraints->penalty_value(*d.constraint_work);
}

// The same for the derivatives, after the cost's. contact_derivatives: d.deriv holds the stance
// feet's dvc_dq (from the contact dynamics' derivatives or frame_point_derivatives).
void constraint_derivatives(WholeBodyData& d, const std::optional<KnotConstraints>& constraints,
                            const ConstVecRef& x, const ConstVecRef& u,
                            const StanceFeet* feet = nullptr, bool contact_derivatives = false) {
  if (!constraints) return;
  KnotShared& shared = *d.cost_work->shared;
  share_feet(shared, feet);
  shared.contact_dv_dq = contact_derivatives ? &d.deriv.dvc_dq : nullptr;
  constraints->evaluate_diff(*d.constraint_work, x, u);
  constraints->add_penalty_derivatives(*d.constraint_work, d);
}

}  // namespace

const KnotConstraints* knot_constraints(const ocp::ActionModel& model) {
  const std::optional<KnotConstraints>* c = nullptr;
  if (auto* m = dynamic_cast<const ContactActionModel*>(&model)) c = &m->constraints();
  if (auto* m = dynamic_cast<const ImpulseActionModel*>(&model)) c = &m->constraints();
  if (auto* m = dynamic_cast<const TerminalActionModel*>(&model)) c = &m->constraints();
  return c && *c ? &**c : nullptr;
}

WholeBodyData::WholeBodyData(const model::Model& model, int nu, const KnotCost& knot_cost)
    : ocp::ActionData(model.nq + model.nv, 2 * model.nv, nu), pin(model, kNumLegs),
      deriv(model, kNumLegs), cost_work(knot_cost.create_data()), tau(VecX::Zero(model.nv)),
      a(VecX::Zero(model.nv)), lambda(VecX::Zero(0)), lambda_x(MatX::Zero(0, 2 * model.nv)),
      lambda_u(MatX::Zero(0, nu)) {}

// ---------------------------------------------------------------------------------------------

ContactActionModel::ContactActionModel(std::shared_ptr<const MultibodyState> state, double dt,
                                       StanceFeet contacts, ContactSettings settings, KnotCost cost,
                                       std::optional<KnotConstraints> constraints,
                                       std::shared_ptr<const Integrator> integrator)
    : ocp::ActionModel(state, state ? state->nv() - 6 : 0), mstate_(std::move(state)), dt_(dt),
      contacts_(std::move(contacts)), settings_(settings), cost_(std::move(cost)),
      constraints_(std::move(constraints)),
      integrator_(integrator ? std::move(integrator) : default_integrator(contacts_, settings_)) {
  ensure(dt > 0.0, "ContactActionModel: time step must be positive, got {}", dt);
  check_feet(contacts_, "ContactActionModel");
  ensure(num_contacts() <= kNumLegs, "ContactActionModel: at most {} contacts", kNumLegs);
  ensure(settings_.baumgarte_position == 0.0 || contacts_.anchors.size() == contacts_.frames.size(),
         "ContactActionModel: Baumgarte position stabilisation needs one anchor per contact");
  ensure(!integrator_->flight_only() || num_contacts() == 0,
         "ContactActionModel: the {} step is for flight nodes, this one has {} contacts",
         integrator_->name(), num_contacts());
}

std::unique_ptr<ocp::ActionData> ContactActionModel::create_data() const {
  auto d = std::make_unique<WholeBodyData>(mstate_->model(), nu(), cost_);
  const int n = 3 * num_contacts();
  d->lambda = VecX::Zero(n);
  d->lambda_x = MatX::Zero(n, 2 * mstate_->nv());
  d->lambda_u = MatX::Zero(n, nu());
  d->step = integrator_->create_data(mstate_->model());
  make_constraint_work(*d, constraints_);
  return d;
}

void ContactActionModel::set_anchors(std::vector<Vec3> anchors) {
  ensure(anchors.size() == contacts_.frames.size(),
         "ContactActionModel: {} anchors for {} contacts", anchors.size(), contacts_.frames.size());
  contacts_.anchors = std::move(anchors);
}

void ContactActionModel::set_neighbour_forces(std::vector<Vec3> previous, std::vector<Vec3> next) {
  ensure(previous.size() == contacts_.frames.size() && next.size() == contacts_.frames.size(),
         "ContactActionModel: {} previous and {} next forces for {} contacts", previous.size(),
         next.size(), contacts_.frames.size());
  contacts_.previous_forces = std::move(previous);
  contacts_.next_forces = std::move(next);
}

model::ContactOptions ContactActionModel::options() const {
  model::ContactOptions o;
  o.baumgarte_velocity = settings_.baumgarte_velocity;
  o.baumgarte_position = settings_.baumgarte_position;
  o.regularization = settings_.regularization;
  return o;
}

VecX ContactActionModel::contact_forces(model::Data& pin, const ConstVecRef& x,
                                        const ConstVecRef& u) const {
  if (num_contacts() == 0) return VecX();
  const model::Model& m = mstate_->model();
  ensure(x.size() == m.nq + m.nv && u.size() == nu(),
         "ContactActionModel: contact forces at a state of {} and a control of {} entries, "
         "expected {} and {}",
         x.size(), u.size(), m.nq + m.nv, nu());
  VecX tau = VecX::Zero(m.nv);
  tau.tail(m.nv - 6) = u;
  model::contact_dynamics(m, pin, x.head(m.nq), x.tail(m.nv), tau, contacts_.frames, options(),
                          contacts_.anchors);
  return pin.contact_forces();
}

std::string ContactActionModel::name() const {
  return contacts_.legs.empty() ? "flight" : "contact " + legs_name(contacts_);
}

void ContactActionModel::calc(ocp::ActionData& data, const ConstVecRef& x,
                              const ConstVecRef& u) const {
  WholeBodyData& d = cast(data);
  const model::Model& m = mstate_->model();
  const int nq = m.nq;
  const int nv = m.nv;
  const auto q = x.head(nq);
  const auto v = x.tail(nv);
  d.tau.tail(nv - 6) = u;
  if (num_contacts() > 0) {
    d.a = model::contact_dynamics(m, d.pin, q, v, d.tau, contacts_.frames, options(),
                                  contacts_.anchors);
    d.lambda = d.pin.contact_forces();
  } else {
    d.a = model::forward_dynamics(m, d.pin, q, v, d.tau);
  }
  integrator_->step(m, *d.step, q, v, d.a, dt_, d.xnext);
  d.cost = cost_.value(d.pin, *d.cost_work, x, u, d.lambda);
  d.cost += constraint_cost(d, constraints_, x, u, &contacts_);
}

void ContactActionModel::calc_diff(ocp::ActionData& data, const ConstVecRef& x,
                                   const ConstVecRef& u) const {
  WholeBodyData& d = cast(data);
  const model::Model& m = mstate_->model();
  const int nq = m.nq;
  const int nv = m.nv;
  const int nj = nv - 6;
  const auto q = x.head(nq);
  const auto v = x.tail(nv);
  d.tau.tail(nj) = u;
  model::DerivativeData& dd = d.deriv;
  if (num_contacts() > 0) {
    model::contact_dynamics_derivatives(m, dd, q, v, d.tau, contacts_.frames, options(),
                                        contacts_.anchors);
    const int n = 3 * num_contacts();
    d.lambda = dd.lambda.head(n);
    d.lambda_x.leftCols(nv) = dd.lambda_dq.topRows(n);
    d.lambda_x.rightCols(nv) = dd.lambda_dv.topRows(n);
    d.lambda_u = dd.lambda_dtau.topRows(n).rightCols(nj);
  } else {
    model::forward_dynamics_derivatives(m, dd, q, v, d.tau);
  }
  d.a = dd.ddq;
  integrator_->step_derivatives(m, *d.step, q, v, d.a, dd.ddq_dq, dd.ddq_dv,
                                dd.ddq_dtau.rightCols(nj), dt_, d.xnext, d.Fx, d.Fu);
  cost_.derivatives(d.pin, *d.cost_work, x, u, d.lambda, d.lambda_x, d.lambda_u, d);
  // contact_dynamics_derivatives left the contacts' Jc and dvc_dq in d.deriv.
  constraint_derivatives(d, constraints_, x, u, &contacts_, num_contacts() > 0);
}

// ---------------------------------------------------------------------------------------------

ImpulseActionModel::ImpulseActionModel(std::shared_ptr<const MultibodyState> state,
                                       StanceFeet contacts, ContactSettings settings, KnotCost cost,
                                       std::optional<KnotConstraints> constraints)
    : ocp::ActionModel(state, 0), mstate_(std::move(state)), contacts_(std::move(contacts)),
      settings_(settings), cost_(std::move(cost)), constraints_(std::move(constraints)) {
  check_feet(contacts_, "ImpulseActionModel");
  ensure(num_contacts() >= 1 && num_contacts() <= kNumLegs,
         "ImpulseActionModel: needs 1 to {} contacts, got {}", kNumLegs, num_contacts());
}

std::unique_ptr<ocp::ActionData> ImpulseActionModel::create_data() const {
  auto d = std::make_unique<WholeBodyData>(mstate_->model(), 0, cost_);
  d->lambda = VecX::Zero(3 * num_contacts());
  d->lambda_x = MatX::Zero(3 * num_contacts(), 2 * mstate_->nv());
  make_constraint_work(*d, constraints_);
  return d;
}

std::string ImpulseActionModel::name() const { return "impulse " + legs_name(contacts_); }

void ImpulseActionModel::calc(ocp::ActionData& data, const ConstVecRef& x,
                              const ConstVecRef&) const {
  WholeBodyData& d = cast(data);
  const model::Model& m = mstate_->model();
  const auto q = x.head(m.nq);
  const auto v = x.tail(m.nv);
  d.a = model::impulse_dynamics(m, d.pin, q, v, contacts_.frames, settings_.restitution,
                                settings_.regularization);
  d.lambda = d.pin.contact_forces();
  d.xnext.head(m.nq) = q;
  d.xnext.tail(m.nv) = d.a;
  d.cost = cost_.value(d.pin, *d.cost_work, x, VecX(), d.lambda);
  d.cost += constraint_cost(d, constraints_, x, VecX());
}

void ImpulseActionModel::calc_diff(ocp::ActionData& data, const ConstVecRef& x,
                                   const ConstVecRef&) const {
  WholeBodyData& d = cast(data);
  const model::Model& m = mstate_->model();
  const int nv = m.nv;
  const auto q = x.head(m.nq);
  const auto v = x.tail(nv);
  model::DerivativeData& dd = d.deriv;
  model::impulse_dynamics_derivatives(m, dd, q, v, contacts_.frames, settings_.restitution,
                                      settings_.regularization);
  d.a = dd.v_plus;
  d.lambda = dd.lambda.head(3 * num_contacts());
  d.Fx.setZero();
  d.Fx.topLeftCorner(nv, nv).setIdentity();
  d.Fx.bottomLeftCorner(nv, nv) = dd.v_plus_dq;
  d.Fx.bottomRightCorner(nv, nv) = dd.v_plus_dv;
  cost_.derivatives(d.pin, *d.cost_work, x, VecX(), d.lambda, d.lambda_x, d.lambda_u, d);
  if (constraints_) {
    const int n = 3 * num_contacts();
    d.lambda_x.leftCols(nv) = dd.lambda_dq.topRows(n);
    d.lambda_x.rightCols(nv) = dd.lambda_dv.topRows(n);
    constraint_derivatives(d, constraints_, x, VecX());
  }
}

// ---------------------------------------------------------------------------------------------

TerminalActionModel::TerminalActionModel(std::shared_ptr<const MultibodyState> state, KnotCost cost,
                                         std::optional<KnotConstraints> constraints)
    : ocp::ActionModel(state, 0), mstate_(std::move(state)), cost_(std::move(cost)),
      constraints_(std::move(constraints)) {}

std::unique_ptr<ocp::ActionData> TerminalActionModel::create_data() const {
  auto d = std::make_unique<WholeBodyData>(mstate_->model(), 0, cost_);
  make_constraint_work(*d, constraints_);
  return d;
}

void TerminalActionModel::calc(ocp::ActionData& data, const ConstVecRef& x,
                               const ConstVecRef&) const {
  WholeBodyData& d = cast(data);
  d.xnext = x;
  d.cost = cost_.value(d.pin, *d.cost_work, x, VecX(), d.lambda);
  d.cost += constraint_cost(d, constraints_, x, VecX());
}

void TerminalActionModel::calc_diff(ocp::ActionData& data, const ConstVecRef& x,
                                    const ConstVecRef&) const {
  WholeBodyData& d = cast(data);
  const model::Model& m = mstate_->model();
  d.Fx.setIdentity();
  cost_.derivatives(d.pin, *d.cost_work, x, VecX(), d.lambda, d.lambda_x, d.lambda_u, d);
  if (!constraints_) return;
  // The stance feet's J and d(J v)/dq for the stance_speed rows (no contact dynamics here).
  const motion::ContactSet& stance = constraints_->settings().contacts;
  if (motion::count(stance) > 0) {
    d.a.setZero();  // the terminal state has no acceleration of its own: its scratch serves
    model::kinematics_derivatives(m, d.deriv, x.head(m.nq), x.tail(m.nv), d.a);
    int c = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!stance[static_cast<std::size_t>(leg)]) continue;
      model::frame_point_derivatives(
          m, d.deriv, constraints_->feet()[static_cast<std::size_t>(leg)],
          d.deriv.Jc.middleRows(3 * c, 3), d.deriv.dvc_dq.middleRows(3 * c, 3),
          d.deriv.dac_dq.middleRows(3 * c, 3), d.deriv.dac_dv.middleRows(3 * c, 3));
      ++c;
    }
  }
  constraint_derivatives(d, constraints_, x, VecX(), nullptr, motion::count(stance) > 0);
}

}  // namespace mato::wholebody
