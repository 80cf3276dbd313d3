#include "view_build.hpp"

#include <filesystem>

#include "mato/core/error.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "plan_file.hpp"

namespace mato::cli {

namespace fs = std::filesystem;

ViewScene build_view_scene(const ViewInputs& in) {
  const PlanFile plan_file = load_plan_file(in.plan_path);
  const motion::Trajectory& plan = plan_file.trajectory;
  ensure(!plan.empty(), "plan '{}' has no knots (a failed plan?)", in.plan_path);
  const std::string spec_path = resolve_motion_file(in.plan_path, plan, in.motion);
  const std::string robots_dir =
      in.robots_dir.empty()
          ? (fs::path(spec_path).parent_path() / ".." / "robots").lexically_normal().string()
          : in.robots_dir;
  const motion::MotionSpec spec = motion::load_motion_spec(spec_path, robots_dir);
  ensure(plan.robot == spec.robot, "plan '{}' is for robot '{}', motion spec '{}' for '{}'",
         in.plan_path, plan.robot, spec_path, spec.robot);
  if (in.flight && !in.flight->robot.empty()) {
    ensure(in.flight->robot == plan.robot, "flight '{}' is of robot '{}', plan '{}' for '{}'",
           in.flight->log_path, in.flight->robot, in.plan_path, plan.robot);
  }
  const model::Robot robot =
      model::load_robot((fs::path(robots_dir) / (spec.robot + ".yaml")).string());

  ViewScene scene;
  scene.title = spec.name + ": plan " + fs::path(in.plan_path).filename().string();
  scene.motion = spec.name;
  scene.robot = spec.robot;
  scene.bodies = robot.model.body_names;
  scene.shapes = robot_visuals(robot.config.urdf_path, robot.model);
  scene.terrain = spec.terrain;
  scene.tracks.push_back(
      plan_track(plan, robot, in.plan_path, plan_file.cen_semi_axes, plan_file.cen_ellipsoid_rpy));
  if (in.flight) {
    const report::FlightLog log = report::load_flight_log(in.flight->log_path, robot.model);
    const FlightWindow window{in.flight->plan_start_s, -in.lead_s, plan.duration() + in.tail_s,
                              0.01};
    scene.tracks.push_back(flight_track(log, robot, window, in.flight->log_path));
    scene.title +=
        ", flight " + (in.flight->label.empty() ? fs::path(in.flight->log_path).filename().string()
                                                : in.flight->label);
  }
  return scene;
}

}  // namespace mato::cli
