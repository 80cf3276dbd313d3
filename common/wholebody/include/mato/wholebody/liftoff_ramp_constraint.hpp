#pragma once
// Constraint term (knot_constraints.hpp) `liftoff_ramp`: per stance leg that lifts off later in
// the plan, its normal force below a cap that falls to zero at the lift-off,
// (n . f - cap) / unit <= 0 with cap = rate x (time from the knot to the lift-off). The forces
// are held over each knot's step, so at a bounded rate of change a force must come down to
// rate x dt in the last step before the leg leaves the ground. Without it the whole-body plans
// push off in that last step alone (the twisting jump: 0 N, then 817 N on four feet; the
// parkour's first hop: 0.4 N, then 134 N per front foot), a step of force no leg on compliant
// ground delivers in 10 ms, and the flight starts with the wrong momentum (docs/RESULTS.md).
// f is the leg's contact force, read from KnotShared with its derivatives through the contact
// dynamics.
#include <array>
#include <vector>

#include "mato/motion/legs.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class LiftoffRampConstraint final : public ocp::Residual {
 public:
  // contacts: the legs carrying forces at the knot, in leg order (KnotShared's lambda);
  // caps: N per leg, one row for each contact leg with a finite cap; unit: N.
  LiftoffRampConstraint(int ndx, int nu, const motion::ContactSet& contacts,
                        const std::array<Vec3, kNumLegs>& normals,
                        const std::array<double, kNumLegs>& caps, double unit);
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  struct Row {
    int block;    // the leg's index among the contact legs (its 3 entries of lambda)
    Vec3 normal;  // terrain normal at the leg
    double cap;   // N
  };
  std::vector<Row> rows_;
  int contacts_;
  double unit_;
};

}  // namespace mato::wholebody
