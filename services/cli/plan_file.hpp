#pragma once
// Reading a plan file as the user names it: `mato plan --out`'s mato.trajectory JSON or a
// stored plan record (mato.plan, report_store.hpp), and finding the motion spec it belongs to.
// Shared by `mato check`, `mato execute --plan`, `mato report` and `mato view`.
#include <string>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::cli {

struct PlanFile {
  motion::Trajectory trajectory;  // the whole-body plan
  // A plan record's equimomental-ellipsoid semi-axes of its final CEN solution, per CEN knot
  // (report::PlanRecord::semi_axes); empty for a bare trajectory.
  std::vector<Vec3> cen_semi_axes;
  // Its orientation gamma per CEN knot (report::PlanRecord::ellipsoid_rpy); empty for a bare
  // trajectory or a record written before it was stored.
  std::vector<Vec3> cen_ellipsoid_rpy;
};

// Either format. Throws mato::Error naming the file when it is missing, not JSON, or neither
// format.
PlanFile load_plan_file(const std::string& path);
motion::Trajectory load_plan_trajectory(const std::string& path);

// The motion spec file of a plan: `motion` itself when it is an existing file, else the motion
// named `motion` (or, when empty, the plan's own motion name) in deploy/motions. Throws
// mato::Error naming the plan and the motion when there is none.
std::string resolve_motion_file(const std::string& plan_path, const motion::Trajectory& plan,
                                const std::string& motion);

}  // namespace mato::cli
