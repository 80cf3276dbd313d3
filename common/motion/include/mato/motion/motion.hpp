#pragma once
// Everything of mato::motion.
#include "mato/motion/contact_schedule.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/motion/residuals.hpp"
#include "mato/motion/terrain.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/motion/trajectory_json.hpp"
