#pragma once
// A plan file (mato.trajectory JSON, e.g. from `mato plan --out`) judged by mato::check as
// `mato check` judges it: the motion spec from --motion (a file, or a name in deploy/motions) or
// else the plan's own motion name, the robot from <robots>/<spec.robot>.yaml. Shared by
// `mato check` and `mato execute --plan`.
#include <string>

#include "mato/check/report.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::cli {

struct CheckedPlan {
  motion::Trajectory trajectory;
  motion::MotionSpec spec;
  model::Robot robot;
  check::CheckReport report;
};

// `motion`: a spec file, a motion name or empty (the plan's); `robots_dir`: empty for robots/
// beside the motion's folder. Throws mato::Error naming the file for what cannot be read.
CheckedPlan check_plan_file(const std::string& plan_path, const std::string& motion,
                            std::string robots_dir);

// "dynamics_base, friction_cone": the checks that fail.
std::string failed_check_names(const check::CheckReport& report);

}  // namespace mato::cli
