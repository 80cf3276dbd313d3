#pragma once
// A small rigid-contact simulation on common/model for closed-loop tests (the ODE simulator is
// another library): the joints get the spine's PD law clamped to the effort limits; feet in
// contact are held where they touched down (bilateral point contacts, Baumgarte-stabilized
// contact dynamics); feet in the air follow forward dynamics; semi-implicit Euler.
#include "mato/control/types.hpp"
#include "mato/model/algorithms.hpp"
#include "mato/model/urdf_loader.hpp"

namespace mato::control::testing {

class ContactSimulation {
 public:
  ContactSimulation(const model::Robot& robot, const ConfigVector& q, const VelocityVector& v,
                    const ContactSet& contacts);
  // Holds the feet in `contacts` where they are now (new contacts anchor at the current foot).
  void set_contacts(const ContactSet& contacts);
  // Applies the command for dt (s).
  void step(const JointCommand& command, double dt);

  const ConfigVector& q() const { return q_; }
  const VelocityVector& v() const { return v_; }
  // Contact force on each foot from the last step (zero in the air), world frame.
  const LegVectors& contact_forces() const { return forces_; }
  const JointVector& torque() const { return tau_; }
  RobotState state() const;

 private:
  const model::Robot& robot_;
  model::Data data_;
  ConfigVector q_;
  VelocityVector v_;
  ContactSet contacts_{};
  std::array<Vec3, kNumLegs> anchors_{};
  LegVectors forces_ = LegVectors::Zero();
  JointVector tau_ = JointVector::Zero();
};

}  // namespace mato::control::testing
