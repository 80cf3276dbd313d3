#pragma once
// The stand after a plan: a constant reference the MPC balances the robot on, for as long as
// nothing else is asked of it (no timer ends it). Made once, when the plan's last knot has
// been reached, from the plan's end and the measured state:
//   contacts  all four feet in stance (with gravity); without gravity nothing can be stood on
//             and the plan's last contact flags (none) are kept
//   feet      where the feet are now (forward kinematics of the measured q), each at the
//             ground height the plan's last knot has under its stance feet
//   base      the orientation the robot has now (not the plan's: see below); the plan's final
//             height (moved by the footholds' mean height change); in xy, where the CoM is
//             over the centroid of the support polygon (the convex hull of the footholds): the
//             most margin to tip on, whatever footholds the landing left.
// Why not the plan's final pose (issue 21): the twisting jump lands pitched 4 deg nose-down on
// three feet (HR unloaded, its foot lifted by the pitch), with FL and HR near the body's
// centre line. Asked to level the body, the MPC (whose model has no foot constraints) made the
// pitch moment with horizontal foot forces (net (-12, -26) N in the world), which the tripod
// turned into a push of the CoM towards FL, 4 cm away: it left the support polygon 1 s after
// the plan and the robot rolled onto its back. Held as landed, with the CoM over the middle of
// the support, HR touches down within 0.8 s and the robot stands (docs/control.md).
//             Without gravity: the plan's final pose placed so that its CoM is the measured
//             one (with zero momentum the CoM cannot move)
//   joints    each stance leg's joints put its foot on its foothold from that base (Newton on
//             the leg's kinematics); legs not in stance keep the plan's last joints
//   rates     zero: base and joint velocities, momentum, joint accelerations
//   forces    the weight shared by the stance feet with no moment about the CoM (the
//             least-norm vertical forces), zero without gravity
// Nothing here allocates (the workspace is held by StandReferenceMaker).
#include <array>

#include "mato/control/leg_kinematics.hpp"
#include "mato/control/plan.hpp"
#include "mato/model/data.hpp"
#include "mato/model/model.hpp"

namespace mato::control {

using Vec2 = Eigen::Vector2d;

// The area centroid of the convex hull of the stance feet's xy (the mean for one or two feet or
// collinear ones).
Vec2 support_centroid(const LegVectors& feet, const ContactSet& stance);

class StandReferenceMaker {
 public:
  StandReferenceMaker(const model::Model& model,
                      std::array<model::FrameIndex, kNumLegs> foot_frames);

  // The stand at the end of `plan` for the robot at q. Returns the largest foothold error left
  // by the joints' solution (m; ~0 unless a foothold is out of the leg's reach).
  double make(const Plan& plan, const ConfigVector& q, ReferencePoint& out);

 private:
  double solve_legs(const LegVectors& footholds, ConfigVector& q);  // largest foot error left

  const model::Model& model_;
  model::Data data_;
  LegKinematics kin_;
  ReferencePoint end_;
};

}  // namespace mato::control
