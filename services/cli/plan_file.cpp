#include "plan_file.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "deploy_dir.hpp"
#include "mato/core/error.hpp"
#include "mato/motion/motion_catalog.hpp"
#include "mato/motion/trajectory_json.hpp"
#include "mato/report/plan_record.hpp"

namespace mato::cli {

namespace fs = std::filesystem;

PlanFile load_plan_file(const std::string& path) {
  ensure(fs::is_regular_file(path), "plan file '{}' does not exist", path);
  std::ifstream in(path);
  ensure(in.good(), "plan file '{}': cannot open", path);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  if (text.find("\"mato.plan\"") != std::string::npos) {
    report::PlanRecord record = report::plan_record_from_json(text, path);
    return {std::move(record.trajectory), std::move(record.semi_axes),
            std::move(record.ellipsoid_rpy)};
  }
  return {motion::trajectory_from_json(text, path), {}, {}};
}

motion::Trajectory load_plan_trajectory(const std::string& path) {
  return load_plan_file(path).trajectory;
}

std::string resolve_motion_file(const std::string& plan_path, const motion::Trajectory& plan,
                                const std::string& motion) {
  if (!motion.empty() && fs::exists(motion)) return motion;
  const std::string name = motion.empty() ? plan.motion : motion;
  ensure(!name.empty(), "plan '{}' names no motion: pass --motion", plan_path);
  ensure(motion::MotionCatalog::is_name(name), "motion file '{}' does not exist", name);
  try {
    return motion::MotionCatalog(default_deploy_dir() + "/motions", "").path_of(name);
  } catch (const Error& e) {
    fail("plan '{}': {}: pass --motion", plan_path, e.what());
  }
}

}  // namespace mato::cli
