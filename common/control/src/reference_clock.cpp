#include "mato/control/reference_clock.hpp"

namespace mato::control {

void sample_reference(const Plan& plan, const ReferenceClock& clock, double offset,
                      ReferencePoint& out, ReferencePoint& scratch) {
  plan.sample(clock.base + offset, out);
  if (clock.is_uniform()) return;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double t = clock.legs[static_cast<std::size_t>(leg)];
    if (t == clock.base) continue;
    plan.sample(t + offset, scratch);
    const int j = kJointsPerLeg * leg;
    out.knot.q.segment<kJointsPerLeg>(7 + j) = scratch.knot.q.segment<kJointsPerLeg>(7 + j);
    out.knot.v.segment<kJointsPerLeg>(6 + j) = scratch.knot.v.segment<kJointsPerLeg>(6 + j);
    out.knot.tau.segment<kJointsPerLeg>(j) = scratch.knot.tau.segment<kJointsPerLeg>(j);
    out.joint_acceleration.segment<kJointsPerLeg>(j) =
        scratch.joint_acceleration.segment<kJointsPerLeg>(j);
    out.knot.feet.col(leg) = scratch.knot.feet.col(leg);
    out.knot.forces.col(leg) = scratch.knot.forces.col(leg);
    out.knot.contacts[static_cast<std::size_t>(leg)] =
        scratch.knot.contacts[static_cast<std::size_t>(leg)];
  }
}

}  // namespace mato::control
