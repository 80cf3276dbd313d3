#pragma once
// The stand after a plan: a constant reference the MPC balances the robot on, for as long as
// nothing else is asked of it (no timer ends it). Made once, when the plan's last knot has
// been reached, from the plan's end and the measured state:
//   contacts  all four feet in stance (with gravity); without gravity nothing can be stood on
//             and the plan's last contact flags (none) are kept
//   feet      where the feet are now (forward kinematics of the measured q), each at the
//             ground height the plan's last knot has under its stance feet
//   base      the plan's final orientation; its final position moved with the support: the
//             base stands over the measured footholds as the plan's final base stood over the
//             plan's final footholds (xy by the footholds' mean, z by their mean height).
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

class StandReferenceMaker {
 public:
  StandReferenceMaker(const model::Model& model, std::array<model::FrameIndex, kNumLegs> foot_frames);

  // The stand at the end of `plan` for the robot at q. Returns the largest foothold error left
  // by the joints' solution (m; ~0 unless a foothold is out of the leg's reach).
  double make(const Plan& plan, const ConfigVector& q, ReferencePoint& out);

 private:
  const model::Model& model_;
  model::Data data_;
  LegKinematics kin_;
  ReferencePoint end_;
};

}  // namespace mato::control
