#pragma once
// A stored plan: what a report needs of one planner run, as one JSON file. Written by
// `mato plan --store` and by `mato report` when it computes a missing plan itself.
//   {"format": "mato.plan", "version": 1, "motion", "robot", "planner": "consensus" | "srbm_ik" |
//   "wbd_only",
//    "variant": "alternating" | "hierarchical" | ..., "status": "done" | "failed" | "cancelled",
//    "reason", "ellipsoid", "cen_s", "wbd_s", "residuals": {"com", "ee", "am", "orientation",
//    "inertia"}, "iterations": [{"iteration", "cen_s", "wbd_s", "wbd_ran", "residuals"}],
//    "semi_axes": [N][3], "ellipsoid_rpy": [N][3], "trajectory": {mato.trajectory},
//    "centroidal_trajectory": {...}}
#include <optional>
#include <string>
#include <vector>

#include "mato/consensus/plan_result.hpp"
#include "mato/core/types.hpp"
#include "mato/motion/residuals.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::report {

struct IterationTimes {
  int iteration = 0;
  double cen_s = 0.0, wbd_s = 0.0;
  motion::ConsensusResiduals residuals;
  bool wbd_ran = true;  // false when the iteration stopped after its CEN solve (residuals zero)
};

struct PlanRecord {
  std::string motion, robot;
  std::string planner = "consensus";  // consensus | srbm_ik | wbd_only
  std::string variant;                // e.g. alternating, hierarchical (free text, for tables)
  std::string status = "failed";      // done | failed | cancelled
  std::string reason;
  bool ellipsoid = false;
  std::vector<IterationTimes> iterations;
  std::vector<Vec3> semi_axes;  // per CEN knot, may be empty
  // The ellipsoid's orientation gamma per CEN knot (roll-pitch-yaw of its axes in the world,
  // rad; centroidal::CentroidalKnot::ellipsoid_rpy), as many as semi_axes; empty in records
  // written before it was stored.
  std::vector<Vec3> ellipsoid_rpy;
  motion::Trajectory trajectory;  // whole-body plan (empty if failed)
  std::optional<motion::Trajectory> centroidal_trajectory;

  bool done() const { return status == "done"; }
  double cen_seconds() const { return consensus::cen_seconds(iterations); }
  double wbd_seconds() const { return consensus::wbd_seconds(iterations); }
  // consensus::final_residuals: of the last iteration whose WBD ran (zeros if none).
  motion::ConsensusResiduals final_residuals() const {
    return consensus::final_residuals(iterations);
  }
};

PlanRecord record_of(const consensus::PlanResult& result, const std::string& variant);

std::string plan_record_to_json(const PlanRecord& record, int indent = -1);
// `source` names the text in errors (a file name).
PlanRecord plan_record_from_json(const std::string& text, const std::string& source);
void save_plan_record(const PlanRecord& record, const std::string& path);
PlanRecord load_plan_record(const std::string& path);

}  // namespace mato::report
