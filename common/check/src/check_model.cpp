#include "mato/check/check_model.hpp"

#include "mato/core/error.hpp"
#include "mato/model/center_of_mass.hpp"

namespace mato::check {

const std::string& CheckModel::joint_name(int j) const {
  return config.legs[static_cast<std::size_t>(j / kJointsPerLeg)]
      .joints[static_cast<std::size_t>(j % kJointsPerLeg)];
}

CheckModel make_check_model(const model::Robot& robot, const motion::MotionSpec& spec,
                            const CheckBounds& bounds) {
  ensure(spec.robot == robot.config.robot, "check: motion '{}' is for robot '{}', not '{}'",
         spec.name, spec.robot, robot.config.robot);
  CheckModel cm;
  cm.model = robot.model;
  cm.model.gravity = spec.gravity;  // RNEA's gravity is the motion's (zero for zero-g)
  cm.config = robot.config;
  cm.feet = robot.foot_frames;
  cm.spec = spec;
  cm.bounds = bounds;
  cm.mass = model::total_mass(cm.model);
  cm.weight = cm.mass * kStandardGravity;
  cm.contact_free = true;
  for (int k = 0; k < spec.knot_count() && cm.contact_free; ++k) {
    cm.contact_free = motion::count(spec.contacts_at_knot(k)) == 0;
  }
  return cm;
}

}  // namespace mato::check
