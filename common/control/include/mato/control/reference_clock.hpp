#pragma once
// Where on the plan each part of the robot is. Normally everything follows the nominal plan
// time; after an early touchdown (Sec. V-B) a leg's clock jumps ahead to its touchdown point,
// and once all four legs are down the base and momentum clock does too (touchdown.hpp).
#include <array>

#include "mato/control/plan.hpp"

namespace mato::control {

struct ReferenceClock {
  double base = 0.0;                    // base pose, base velocity, momentum, CoM
  std::array<double, kNumLegs> legs{};  // each leg's joints, foot, force and contact flag

  static ReferenceClock uniform(double t) { return {t, {t, t, t, t}}; }
  bool is_uniform() const {
    for (double leg : legs) {
      if (leg != base) return false;
    }
    return true;
  }
};

// The plan as the clock sees it `offset` seconds ahead: base quantities (q[0:7], v[0:6], h,
// com, rpy) at clock.base + offset, each leg's joints (q, v, tau, acceleration), foot,
// contact force and contact flag at clock.legs[j] + offset. `scratch` is a workspace.
void sample_reference(const Plan& plan, const ReferenceClock& clock, double offset,
                      ReferencePoint& out, ReferencePoint& scratch);

}  // namespace mato::control
