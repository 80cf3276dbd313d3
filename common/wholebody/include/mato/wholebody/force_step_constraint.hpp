#pragma once
// Constraint term (knot_constraints.hpp) `force_step`: a stance foot's contact force changes by
// at most `step` (N, per world axis) from one knot to the next within a stance,
//   +-(f_k - f_neighbour)_i / unit - step / unit <= 0,  i = x, y, z,
// against the force of the neighbouring running knot (the one before, and the one after) of the
// same stance. The forces are held over each knot's step, so step = rate x dt bounds the rate
// at which a leg on compliant ground, driven through a finite control loop, must change its push
// (the lift-off end of a stance has its own exact rows, liftoff_ramp). A touchdown starts a
// stance afresh: its impact may jump.
//
// The neighbours' forces are the previous iterate's (KnotShared::previous_forces, next_forces,
// which the problem moves between solves, constrained_wholebody_problem.hpp), so the rows are
// exact at the loop's fixed point, where the anchors stop moving. Why not the exact coupling:
// f_(k-1) in the DDP's state would need every action model, the warm start and the solution to
// carry it; the lagged neighbour is the foothold rows' scheme, already the loop's.
#include <vector>

#include "mato/motion/legs.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class ForceStepConstraint final : public ocp::Residual {
 public:
  // contacts: the legs carrying forces at the knot, in leg order (KnotShared's lambda);
  // previous / next: those of them whose stance continues from the knot before / to the knot
  // after (6 rows per leg and neighbour); step: N; unit: N.
  ForceStepConstraint(int ndx, int nu, const motion::ContactSet& contacts,
                      const motion::ContactSet& previous, const motion::ContactSet& next,
                      double step, double unit);
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  struct Neighbour {
    int block;  // the leg's index among the contact legs (its 3 entries of lambda and anchors)
    bool next;  // the knot after (else the one before)
  };
  std::vector<Neighbour> neighbours_;
  int contacts_;
  double step_;
  double unit_;
};

}  // namespace mato::wholebody
