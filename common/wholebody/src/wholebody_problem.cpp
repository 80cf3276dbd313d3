#include "mato/wholebody/wholebody_problem.hpp"

#include <algorithm>
#include <cmath>

#include "mato/core/error.hpp"
#include "mato/model/center_of_mass.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::wholebody {

namespace {

StanceFeet stance_feet(const motion::ContactSet& contacts,
                       const std::array<model::FrameIndex, kNumLegs>& frames,
                       const motion::LegVectors& anchors) {
  StanceFeet feet;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contacts[static_cast<std::size_t>(leg)]) continue;
    feet.legs.push_back(leg);
    feet.frames.push_back(frames[static_cast<std::size_t>(leg)]);
    feet.anchors.push_back(anchors.col(leg));
  }
  return feet;
}

motion::ContactSet landing_legs(const motion::ContactSet& before, const motion::ContactSet& now) {
  motion::ContactSet landing{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    landing[static_cast<std::size_t>(leg)] =
        now[static_cast<std::size_t>(leg)] && !before[static_cast<std::size_t>(leg)];
  }
  return landing;
}

}  // namespace

CostWeights with_motion_tracking(CostWeights weights, const motion::WholeBodyTracking& tracking) {
  using motion::TrackingTerm;
  // Specs from YAML or a PlanRequest are checked on the way in; one built in code is not.
  for (int i = 0; i < motion::kNumTrackingTerms; ++i) {
    const std::optional<double>& w = tracking.weights[static_cast<std::size_t>(i)];
    ensure(!w || (std::isfinite(*w) && *w >= 0.0),
           "whole-body tracking weight '{}' is {}: expected a finite weight >= 0",
           motion::tracking_term_name(TrackingTerm(i)), w.value_or(0.0));
  }
  if (auto w = tracking[TrackingTerm::Com]) weights.com = *w;
  if (auto w = tracking[TrackingTerm::LinearMomentum]) weights.momentum.head<3>().setConstant(*w);
  if (auto w = tracking[TrackingTerm::AngularMomentum]) weights.momentum.tail<3>().setConstant(*w);
  if (auto w = tracking[TrackingTerm::FeetSwing]) weights.feet_swing = *w;
  if (auto w = tracking[TrackingTerm::FeetStance])
    weights.feet_stance = weights.feet_touchdown = *w;
  if (auto w = tracking[TrackingTerm::BaseOrientation]) weights.base_orientation = *w;
  return weights;
}

WholeBodyProblem::WholeBodyProblem(const model::Robot& robot, const motion::MotionSpec& spec,
                                   const CentroidalReference& reference, const VecX& x0,
                                   WholeBodyProblemSettings settings)
    : spec_(spec), reference_(reference), settings_(std::move(settings)), feet_(robot.foot_frames) {
  check_reference(reference_, spec_);
  settings_.weights = with_motion_tracking(settings_.weights, spec_.options.wholebody_tracking);
  // The whole-body limits a motion sets for itself (MotionOptions).
  if (spec_.options.force_rate) settings_.force_rate = *spec_.options.force_rate;
  if (spec_.options.swing_clearance) settings_.swing_clearance = *spec_.options.swing_clearance;
  model::Model m = robot.model;
  m.gravity = spec_.gravity;
  model_ = std::make_shared<const model::Model>(std::move(m));
  state_ = std::make_shared<const MultibodyState>(model_);
  ensure(x0.size() == state_->nx(), "whole-body problem '{}': x0 has {} entries, expected {}",
         spec_.name, x0.size(), state_->nx());
  ensure(model_->nv - 6 == kNumJoints, "whole-body problem: robot '{}' has {} joints, expected {}",
         model_->name, model_->nv - 6, kNumJoints);

  const int n_knots = spec_.knot_count();
  const double dt = spec_.options.time_step;
  const ContactSettings& contact = settings_.contact;
  ensure(contact.baumgarte_velocity >= 0.0 && contact.baumgarte_velocity * dt <= 1.5,
         "whole-body problem '{}': baumgarte_velocity {} with time step {} s gives kd dt = {}, "
         "outside [0, 1.5]",
         spec_.name, contact.baumgarte_velocity, dt, contact.baumgarte_velocity * dt);
  ensure(contact.baumgarte_position >= 0.0 && contact.baumgarte_position * dt * dt <= 0.5,
         "whole-body problem '{}': baumgarte_position {} with time step {} s gives kp dt^2 = {}, "
         "outside [0, 0.5]",
         spec_.name, contact.baumgarte_position, dt, contact.baumgarte_position * dt * dt);
  ensure(
      std::isfinite(settings_.swing_clearance) && settings_.swing_clearance >= 0.0 &&
          settings_.swing_clearance_ramp >= 0,
      "whole-body problem '{}': swing_clearance must be a finite length >= 0 (got {}) and its ramp >= 0 "
      "knots (got {})",
      spec_.name, settings_.swing_clearance, settings_.swing_clearance_ramp);
  ensure(contact.regularization >= 0.0 && contact.restitution >= 0.0 && contact.restitution <= 1.0,
         "whole-body problem '{}': contact regularization must be >= 0 and restitution in [0, 1]",
         spec_.name);
  ensure(std::isfinite(settings_.liftoff_force_rate) && settings_.liftoff_force_rate >= 0.0,
         "whole-body problem '{}': liftoff_force_rate is {} N/s, must be finite and >= 0 (0: off)",
         spec_.name, settings_.liftoff_force_rate);
  const double force_rate = settings_.force_rate;
  ensure(std::isfinite(force_rate) && force_rate >= 0.0,
         "whole-body problem '{}': force_rate is {} N/s, must be finite and >= 0 (0: off)",
         spec_.name, force_rate);
  // The force_step rows bring a force down to zero at a lift-off at their rate too: the
  // liftoff_ramp rows at the lower of the two rates are exact at the lift-off end.
  force_steps_ = force_rate > 0.0 && settings_.constraints;
  double liftoff_rate = settings_.liftoff_force_rate;
  if (force_rate > 0.0) {
    liftoff_rate = liftoff_rate > 0.0 ? std::min(liftoff_rate, force_rate) : force_rate;
  }
  ContactSettings running_contact = contact;
  bool ever_in_contact = false;
  for (int k = 0; k < n_knots && !ever_in_contact; ++k) {
    ever_in_contact = motion::count(spec_.contacts_at_knot(k)) > 0;
  }
  running_contact.momentum_conserving_flight =
      settings_.flight_step == FlightStep::MomentumConserving;
  const int nv = model_->nv;
  VecX standing = model::neutral(*model_);
  for (int j = 0; j < kNumJoints; ++j) standing[7 + j] = robot.config.standing_joints[j];
  standing_ = standing;

  if (settings_.constraints) {
    // The constraints take the barriers' place (penalties do not hold).
    settings_.weights.joint_limits = 0.0;
    settings_.weights.torque_limits = 0.0;
    settings_.weights.friction = 0.0;
  }
  // Motions that never touch the ground have no terrain to keep the feet above.
  const auto terrain =
      ever_in_contact ? std::make_shared<const motion::Terrain>(spec_.terrain) : nullptr;
  const double body_weight = model::total_mass(*model_) * std::max(spec_.gravity.norm(), 9.81);
  body_weight_ = body_weight;
  // The clearance a swing foot keeps at knot k: swing_clearance, less near the swing's ends
  // (knots since lift-off, or to touchdown when the leg lands again within the plan).
  const int ramp = std::max(1, settings_.swing_clearance_ramp);
  auto swing_clearance = [&](int k, int leg) {
    const auto stance_at = [&](int i) {
      return spec_.contacts_at_knot(i)[static_cast<std::size_t>(leg)];
    };
    if (stance_at(k)) return 0.0;
    int since = 0, until = ramp;
    while (since < ramp && k - since - 1 >= 0 && !stance_at(k - since - 1)) ++since;
    if (k - since - 1 < 0) since = ramp;  // swinging since the start: no lift-off to ramp from
    for (int i = 1; i <= ramp && k + i < n_knots; ++i) {
      if (stance_at(k + i)) {
        until = i - 1;
        break;
      }
    }
    return settings_.swing_clearance *
           std::min(1.0, std::min(since, until) / static_cast<double>(ramp));
  };
  // The cap on a stance leg's normal force over knot k's step: rate x the time from the step's
  // start to the leg's lift-off (the first knot of its next swing), none when it stands to the
  // end. The force is held over the step, so the last step before lift-off gets rate x dt.
  auto liftoff_force_cap = [&](int k, int leg, double rate) {
    for (int i = k + 1; i < n_knots; ++i) {
      if (!spec_.contacts_at_knot(i)[static_cast<std::size_t>(leg)]) return rate * (i - k) * dt;
    }
    return kNoCap;
  };
  auto constraints = [&](int k, KnotConstraintKind kind, const motion::ContactSet& contacts,
                         const motion::ContactSet& landing,
                         const motion::ContactSet& liftoff = {}) -> std::optional<KnotConstraints> {
    if (!settings_.constraints) return std::nullopt;
    const CentroidalKnot& ref = reference_.knots[static_cast<std::size_t>(k)];
    KnotConstraintSettings c;
    c.kind = kind;
    c.contacts = contacts;
    c.landing = landing;
    c.liftoff = liftoff;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      c.normals[leg] = spec_.terrain.normal(ref.feet(0, leg), ref.feet(1, leg));
    }
    c.friction = spec_.options.friction;
    if (kind == KnotConstraintKind::Running && liftoff_rate > 0.0) {
      for (int leg = 0; leg < kNumLegs; ++leg)
        if (contacts[static_cast<std::size_t>(leg)])
          c.liftoff_force_cap[static_cast<std::size_t>(leg)] =
              liftoff_force_cap(k, leg, liftoff_rate);
    }
    if (kind == KnotConstraintKind::Running && force_rate > 0.0) {
      // Neighbours within one stance: a touchdown (of any leg) starts the forces afresh, and the
      // last knot has no running node (no force) after it.
      const auto impact_at = [&](int i) {
        return i > 0 && i < n_knots &&
               motion::count(
                   landing_legs(spec_.contacts_at_knot(i - 1), spec_.contacts_at_knot(i))) > 0;
      };
      c.force_step = force_rate * dt;
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const auto l = static_cast<std::size_t>(leg);
        if (!contacts[l]) continue;
        c.force_step_previous[l] = k > 0 && !impact_at(k) && spec_.contacts_at_knot(k - 1)[l];
        c.force_step_next[l] =
            k + 2 < n_knots && !impact_at(k + 1) && spec_.contacts_at_knot(k + 1)[l];
      }
    }
    c.time_step = dt;
    c.body_weight = body_weight;
    c.foot_radius = robot.config.foot_radius;
    for (int leg = 0; leg < kNumLegs; ++leg)
      c.clearance[static_cast<std::size_t>(leg)] = swing_clearance(k, leg);
    c.terrain = terrain;
    if (k == 0) c.stance_speed = 0.0;  // x0 is given
    if (kind == KnotConstraintKind::Terminal && spec_.final.rpy) {
      c.final_orientation = motion::quaternion_from_rpy(*spec_.final.rpy);
    }
    c.margin = settings_.constraint_margin;
    for (int j = 0; j < kNumJoints; ++j) {
      c.torque_speed[static_cast<std::size_t>(j)] =
          robot.config.joint_limits[static_cast<std::size_t>(j % kJointsPerLeg)].torque_speed;
    }
    return KnotConstraints(model_, feet_, std::move(c));
  };

  auto knot_settings = [&](int k, KnotKind kind, const motion::ContactSet& stance) {
    const CentroidalKnot& ref = reference_.knots[static_cast<std::size_t>(k)];
    KnotCostSettings s;
    s.kind = kind;
    s.scale = kind == KnotKind::Running ? dt : 1.0;
    s.stance = stance;
    s.friction = spec_.options.friction;
    s.weights = settings_.weights;
    if (!ever_in_contact) {
      s.weights.joint_velocity =
          std::max(s.weights.joint_velocity, settings_.contact_free_joint_velocity);
    }
    for (int leg = 0; leg < kNumLegs; ++leg) {
      s.normals[leg] = spec_.terrain.normal(ref.feet(0, leg), ref.feet(1, leg));
    }
    s.target.com = ref.com;
    s.target.momentum = ref.momentum;
    s.target.feet = ref.feet;
    s.target.forces = ref.forces;
    s.target.posture = standing;
    s.target.posture.head<3>() = ref.com;  // unweighted: the CoM term tracks the base
    s.target.posture.segment<4>(3) = ref.orientation.coeffs();
    s.target.velocity = VecX::Zero(nv);
    return s;
  };

  std::vector<ocp::ModelPtr> running;
  motion::ContactSet previous = spec_.contacts_at_knot(0);
  std::array<int, kNumLegs> touchdown;  // per leg: the knot its current stance began, -1 in swing
  touchdown.fill(-1);
  for (int k = 0; k < n_knots; ++k) {
    const motion::ContactSet now = spec_.contacts_at_knot(k);
    const CentroidalKnot& ref = reference_.knots[static_cast<std::size_t>(k)];
    const motion::ContactSet landing = landing_legs(previous, now);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!now[static_cast<std::size_t>(leg)]) touchdown[static_cast<std::size_t>(leg)] = -1;
      else if (touchdown[static_cast<std::size_t>(leg)] < 0)
        touchdown[static_cast<std::size_t>(leg)] = k;
    }
    if (k > 0 && settings_.impact_nodes && motion::count(landing) > 0) {
      KnotCost cost(model_, feet_, knot_settings(k, KnotKind::Impact, landing));
      running.push_back(std::make_shared<ImpulseActionModel>(
          state_, stance_feet(now, feet_, ref.feet), settings_.contact, std::move(cost),
          constraints(k, KnotConstraintKind::Impact, now, landing)));
      nodes_.push_back({NodeKind::Impulse, k, now});
    }
    state_of_knot_.push_back(static_cast<int>(running.size()));
    if (k + 1 < n_knots) {
      KnotCost cost(model_, feet_, knot_settings(k, KnotKind::Running, now));
      auto node = std::make_shared<ContactActionModel>(
          state_, dt, stance_feet(now, feet_, ref.feet), running_contact, std::move(cost),
          constraints(k, KnotConstraintKind::Running, now, k > 0 ? landing : motion::ContactSet{},
                      landing_legs(now, previous)));
      contact_of_knot_.push_back(-1);
      if (motion::count(now) > 0) {
        std::vector<int> since;
        for (int leg : node->contacts().legs)
          since.push_back(touchdown[static_cast<std::size_t>(leg)]);
        if (force_steps_) {
          // Until an iterate holds them: CEN's forces at the neighbouring knots.
          const KnotConstraintSettings& rows = node->constraints()->settings();
          std::vector<Vec3> before, after;
          for (int leg : node->contacts().legs) {
            const auto l = static_cast<std::size_t>(leg);
            before.push_back(
                rows.force_step_previous[l]
                    ? Vec3(reference_.knots[static_cast<std::size_t>(k - 1)].forces.col(leg))
                    : Vec3::Zero());
            after.push_back(
                rows.force_step_next[l]
                    ? Vec3(reference_.knots[static_cast<std::size_t>(k + 1)].forces.col(leg))
                    : Vec3::Zero());
          }
          node->set_neighbour_forces(std::move(before), std::move(after));
        }
        contact_of_knot_.back() = static_cast<int>(contact_models_.size());
        contact_models_.push_back(node);
        touchdown_knots_.push_back(std::move(since));
        contact_knots_.push_back(k);
      }
      running.push_back(std::move(node));
      nodes_.push_back({motion::count(now) > 0 ? NodeKind::Contact : NodeKind::Flight, k, now});
    }
    previous = now;
  }
  KnotCostSettings terminal =
      knot_settings(n_knots - 1, KnotKind::Terminal, spec_.contacts_at_knot(n_knots - 1));
  if (spec_.final.rpy) {
    terminal.target.posture.segment<4>(3) = motion::quaternion_from_rpy(*spec_.final.rpy).coeffs();
  }
  auto terminal_model =
      std::make_shared<TerminalActionModel>(state_, KnotCost(model_, feet_, std::move(terminal)),
                                            constraints(n_knots - 1, KnotConstraintKind::Terminal,
                                                        spec_.contacts_at_knot(n_knots - 1), {}));
  problem_ =
      std::make_unique<ocp::ShootingProblem>(x0, std::move(running), std::move(terminal_model));
}

std::vector<std::vector<Vec3>> WholeBodyProblem::touchdown_anchors(const std::vector<VecX>& xs,
                                                                   double& offset) const {
  ensure(static_cast<int>(xs.size()) == problem_->horizon() + 1,
         "touchdown anchors: {} states for a horizon of {}", xs.size(), problem_->horizon());
  const model::Model& m = *model_;
  model::Data data(m);
  // Foot positions at each touchdown knot, computed once per knot.
  std::vector<std::optional<motion::LegVectors>> feet_at(static_cast<std::size_t>(knot_count()));
  auto feet_at_knot = [&](int knot) -> const motion::LegVectors& {
    auto& slot = feet_at[static_cast<std::size_t>(knot)];
    if (!slot) {
      const VecX& x = knot == 0 ? problem_->x0() : xs[static_cast<std::size_t>(state_index(knot))];
      model::forward_kinematics(m, data, x.head(m.nq));
      motion::LegVectors p;
      for (int leg = 0; leg < kNumLegs; ++leg) {
        p.col(leg) =
            model::frame_placement(m, data, feet_[static_cast<std::size_t>(leg)]).translation;
      }
      slot = p;
    }
    return *slot;
  };
  offset = 0.0;
  std::vector<std::vector<Vec3>> anchors(contact_models_.size());
  for (std::size_t i = 0; i < contact_models_.size(); ++i) {
    const StanceFeet& feet = contact_models_[i]->contacts();
    for (std::size_t c = 0; c < feet.legs.size(); ++c) {
      anchors[i].push_back(feet_at_knot(touchdown_knots_[i][c]).col(feet.legs[c]));
      offset = std::max(offset, (anchors[i].back() - feet.anchors[c]).norm());
    }
  }
  return anchors;
}

double WholeBodyProblem::anchor_offset(const std::vector<VecX>& xs) const {
  double offset = 0.0;
  touchdown_anchors(xs, offset);
  return offset;
}

std::vector<std::vector<Vec3>> WholeBodyProblem::anchors() const {
  std::vector<std::vector<Vec3>> out;
  for (const auto& node : contact_models_) {
    const StanceFeet& feet = node->contacts();
    std::vector<Vec3>& all = out.emplace_back(feet.anchors);
    all.insert(all.end(), feet.previous_forces.begin(), feet.previous_forces.end());
    all.insert(all.end(), feet.next_forces.begin(), feet.next_forces.end());
  }
  return out;
}

void WholeBodyProblem::restore_anchors(const std::vector<std::vector<Vec3>>& anchors) {
  ensure(anchors.size() == contact_models_.size(), "restore_anchors: {} sets for {} contact nodes",
         anchors.size(), contact_models_.size());
  for (std::size_t i = 0; i < contact_models_.size(); ++i) {
    const std::size_t nc = contact_models_[i]->contacts().legs.size();
    const std::size_t per = force_steps_ ? 3 : 1;
    ensure(anchors[i].size() == per * nc, "restore_anchors: {} entries for {} contacts of node {}",
           anchors[i].size(), nc, i);
    const auto from = [&](std::size_t block) {
      return std::vector<Vec3>(anchors[i].begin() + static_cast<std::ptrdiff_t>(block * nc),
                               anchors[i].begin() + static_cast<std::ptrdiff_t>((block + 1) * nc));
    };
    contact_models_[i]->set_anchors(from(0));
    if (per == 3) contact_models_[i]->set_neighbour_forces(from(1), from(2));
  }
}

std::vector<std::vector<Vec3>> WholeBodyProblem::stance_forces(const std::vector<VecX>& xs,
                                                               const std::vector<VecX>& us) const {
  ensure(static_cast<int>(xs.size()) == problem_->horizon() + 1 &&
             static_cast<int>(us.size()) == problem_->horizon(),
         "stance forces: {} states and {} controls for a horizon of {}", xs.size(), us.size(),
         problem_->horizon());
  model::Data data(*model_, kNumLegs);
  std::vector<std::vector<Vec3>> out(contact_models_.size());
  for (std::size_t i = 0; i < contact_models_.size(); ++i) {
    const auto node = static_cast<std::size_t>(state_index(contact_knots_[i]));
    const VecX lambda = contact_models_[i]->contact_forces(data, xs[node], us[node]);
    for (Eigen::Index c = 0; c < lambda.size() / 3; ++c) out[i].push_back(lambda.segment<3>(3 * c));
  }
  return out;
}

double WholeBodyProblem::neighbour_forces(const std::vector<VecX>& xs, const std::vector<VecX>& us,
                                          std::vector<std::vector<Vec3>>& previous,
                                          std::vector<std::vector<Vec3>>& next) const {
  const std::vector<std::vector<Vec3>> forces = stance_forces(xs, us);
  // The force of `leg` at the contact node of `knot` (the leg is in stance there).
  const auto force_at = [&](int knot, int leg) -> const Vec3& {
    const int i = contact_of_knot_.at(static_cast<std::size_t>(knot));
    ensure(i >= 0, "neighbour forces: knot {} has no contact node", knot);
    const std::vector<int>& legs = contact_models_[static_cast<std::size_t>(i)]->contacts().legs;
    const auto c = std::find(legs.begin(), legs.end(), leg) - legs.begin();
    ensure(c < static_cast<std::ptrdiff_t>(legs.size()),
           "neighbour forces: leg {} not in stance "
           "at knot {}",
           leg, knot);
    return forces[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)];
  };
  double offset = 0.0;
  previous.assign(contact_models_.size(), {});
  next.assign(contact_models_.size(), {});
  for (std::size_t i = 0; i < contact_models_.size(); ++i) {
    const StanceFeet& feet = contact_models_[i]->contacts();
    const KnotConstraints* rows = knot_constraints(*contact_models_[i]);
    const int k = contact_knots_[i];
    for (std::size_t c = 0; c < feet.legs.size(); ++c) {
      const auto leg = static_cast<std::size_t>(feet.legs[c]);
      Vec3 before = Vec3::Zero(), after = Vec3::Zero();
      if (rows && rows->settings().force_step_previous[leg]) before = force_at(k - 1, feet.legs[c]);
      if (rows && rows->settings().force_step_next[leg]) after = force_at(k + 1, feet.legs[c]);
      offset = std::max({offset, (before - feet.previous_forces[c]).cwiseAbs().maxCoeff(),
                         (after - feet.next_forces[c]).cwiseAbs().maxCoeff()});
      previous[i].push_back(before);
      next[i].push_back(after);
    }
  }
  return offset;
}

double WholeBodyProblem::hold_neighbour_forces(const std::vector<VecX>& xs,
                                               const std::vector<VecX>& us) {
  if (!force_steps_) return 0.0;
  std::vector<std::vector<Vec3>> previous, next;
  const double offset = neighbour_forces(xs, us, previous, next);
  for (std::size_t i = 0; i < contact_models_.size(); ++i) {
    contact_models_[i]->set_neighbour_forces(std::move(previous[i]), std::move(next[i]));
  }
  return offset;
}

double WholeBodyProblem::neighbour_force_offset(const std::vector<VecX>& xs,
                                                const std::vector<VecX>& us) const {
  if (!force_steps_) return 0.0;
  std::vector<std::vector<Vec3>> previous, next;
  return neighbour_forces(xs, us, previous, next);
}

double WholeBodyProblem::hold_feet_at_touchdown(const std::vector<VecX>& xs) {
  double offset = 0.0;
  std::vector<std::vector<Vec3>> anchors = touchdown_anchors(xs, offset);
  for (std::size_t i = 0; i < contact_models_.size(); ++i) {
    contact_models_[i]->set_anchors(std::move(anchors[i]));
  }
  return offset;
}

std::optional<int> WholeBodyProblem::step_node(int knot) const {
  if (knot < 0 || knot + 1 >= knot_count()) return std::nullopt;
  return state_index(knot);
}

std::optional<int> WholeBodyProblem::impulse_node(int knot) const {
  if (knot <= 0 || knot >= knot_count()) return std::nullopt;
  const int s = state_index(knot);
  if (s - 1 >= 0 && nodes_[static_cast<std::size_t>(s - 1)].kind == NodeKind::Impulse &&
      nodes_[static_cast<std::size_t>(s - 1)].knot == knot) {
    return s - 1;
  }
  return std::nullopt;
}

}  // namespace mato::wholebody
