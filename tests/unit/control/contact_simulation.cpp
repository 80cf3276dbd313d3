#include "contact_simulation.hpp"

#include <vector>

namespace mato::control::testing {

ContactSimulation::ContactSimulation(const model::Robot& robot, const ConfigVector& q,
                                     const VelocityVector& v, const ContactSet& contacts)
    : robot_(robot), data_(robot.model), q_(q), v_(v) {
  set_contacts(contacts);
}

void ContactSimulation::set_contacts(const ContactSet& contacts) {
  model::forward_kinematics(robot_.model, data_, q_);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    if (contacts[l] && !contacts_[l])
      anchors_[l] = model::frame_placement(robot_.model, data_, robot_.foot_frames[l]).translation;
  }
  contacts_ = contacts;
}

void ContactSimulation::step(const JointCommand& command, double dt) {
  tau_ = command.torque_at(q_.tail<kNumJoints>(), v_.tail<kNumJoints>());
  const auto limit = robot_.model.effort_limit.tail<kNumJoints>();
  tau_ = tau_.cwiseMax(-limit).cwiseMin(limit);
  VecX generalized = VecX::Zero(robot_.model.nv);
  generalized.tail<kNumJoints>() = tau_;
  std::vector<model::FrameIndex> frames;
  std::vector<Vec3> anchors;
  std::vector<int> legs;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contacts_[static_cast<std::size_t>(leg)]) continue;
    frames.push_back(robot_.foot_frames[static_cast<std::size_t>(leg)]);
    anchors.push_back(anchors_[static_cast<std::size_t>(leg)]);
    legs.push_back(leg);
  }
  VecX ddq;
  forces_.setZero();
  if (frames.empty()) {
    ddq = model::forward_dynamics(robot_.model, data_, q_, v_, generalized);
  } else {
    model::ContactOptions options;
    options.baumgarte_velocity = 40.0;
    options.baumgarte_position = 400.0;
    ddq =
        model::contact_dynamics(robot_.model, data_, q_, v_, generalized, frames, options, anchors);
    const VecX lambda = data_.contact_forces();
    for (std::size_t k = 0; k < legs.size(); ++k)
      forces_.col(legs[k]) = lambda.segment<3>(3 * static_cast<Eigen::Index>(k));
  }
  v_ += dt * ddq;
  q_ = model::integrate(robot_.model, q_, v_, dt);
}

RobotState ContactSimulation::state() const {
  RobotState s;
  s.q = q_;
  s.v = v_;
  s.foot_contact = contacts_;
  s.contact_sensing = false;
  return s;
}

}  // namespace mato::control::testing
