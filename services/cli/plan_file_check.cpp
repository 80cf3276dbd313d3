#include "plan_file_check.hpp"

#include <filesystem>

#include "mato/check/check.hpp"
#include "mato/core/error.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/motion/trajectory_json.hpp"
#include "plan_file.hpp"

namespace mato::cli {

namespace fs = std::filesystem;

CheckedPlan check_plan_file(const std::string& plan_path, const std::string& motion,
                            std::string robots_dir) {
  ensure(fs::is_regular_file(plan_path), "plan file '{}' does not exist", plan_path);
  motion::Trajectory plan = motion::load_trajectory(plan_path);
  const std::string motion_path = resolve_motion_file(plan_path, plan, motion);
  if (robots_dir.empty())
    robots_dir =
        (fs::path(motion_path).parent_path() / ".." / "robots").lexically_normal().string();
  motion::MotionSpec spec = motion::load_motion_spec(motion_path, robots_dir);
  ensure(plan.robot == spec.robot, "plan '{}' is for robot '{}', motion spec '{}' for '{}'",
         plan_path, plan.robot, motion_path, spec.robot);
  model::Robot robot = model::load_robot((fs::path(robots_dir) / (spec.robot + ".yaml")).string());
  check::CheckReport report = check::check_plan(robot, spec, plan);
  return {std::move(plan), std::move(spec), std::move(robot), std::move(report)};
}

std::string failed_check_names(const check::CheckReport& report) {
  std::string names;
  for (const check::CheckResult& result : report.results) {
    if (!result.passed())
      names += (names.empty() ? "" : ", ") + std::string(check::check_name(result.kind));
  }
  return names;
}

}  // namespace mato::cli
