#pragma once
// Contract: where the feet are, by the trajectory's contact flags and the model's kinematics
// (kinematics.hpp), against the spec's terrain (terrain_distance.hpp). Per knot and leg:
//   stance (flag true):  |centre velocity| <= stance_speed (m/s),
//                        |sphere distance| <= stance_distance (m),
//                        |p_k - p_first| <= stance_drift (m), p_first = the stance's first knot;
//   landing (first stance knot after a swing): |sphere distance| <= landing_distance (m);
//   swing (flag false):  sphere distance >= swing_clearance (m) where the terrain supports the
//                        point; over a gap or off the terrain there is no floor to hit.
// A stance foot with no surface under it counts as infinitely far (a violation).
#include "mato/check/kinematics.hpp"
#include "mato/check/report.hpp"

namespace mato::check {

struct ContactResults {
  CheckResult speed = make_result(CheckKind::StanceSpeed, Sense::AtMost, "m/s");
  CheckResult distance = make_result(CheckKind::StanceDistance, Sense::AtMost, "m");
  CheckResult drift = make_result(CheckKind::StanceDrift, Sense::AtMost, "m");
  CheckResult landing = make_result(CheckKind::LandingDistance, Sense::AtMost, "m");
  CheckResult swing = make_result(CheckKind::SwingClearance, Sense::AtLeast, "m");
};

ContactResults check_contacts(const CheckModel& cm, const CheckData& data,
                              const motion::Trajectory& trajectory);

}  // namespace mato::check
