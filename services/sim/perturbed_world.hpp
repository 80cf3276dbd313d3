#pragma once
// What mato-sim builds its world from when a perturbation is configured: the robot with its
// drawn masses, inertias, CoM, armature and torque limits, the motion's world with its ground
// raised, the sim config with the drawn friction. Logs the instance (one line, JSON) and writes
// it to config.perturbation_record if set.
#include <optional>

#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/sim/perturbation.hpp"
#include "service_config.hpp"

namespace mato::sim_service {

struct WorldInputs {
  model::Robot robot;                             // the simulated robot (the true one)
  motion::MotionSpec spec;                        // terrain and spawn
  ServiceConfig config;                           // config.sim with the drawn friction
  std::optional<sim::Perturbation> perturbation;  // none: nominal
};

// Throws mato::Error for a ranges file that cannot be read or a record that cannot be written.
WorldInputs world_inputs(const ServiceConfig& config, const model::Robot& robot,
                         const motion::MotionSpec& spec);

}  // namespace mato::sim_service
