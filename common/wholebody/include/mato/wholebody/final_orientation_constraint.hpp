#pragma once
// Constraint term (knot_constraints.hpp) `final_orientation`, an equality at the terminal knot
// when the spec gives a final rpy: the base at the required orientation, e = log(R R_final^T) =
// 0 (rad, world frame), as CEN's last knot has it. Its derivative along the state's (left)
// rotation tangent is J_left(e)^-1: three rows over the base rotation's columns only.
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class FinalOrientationConstraint final : public ocp::Residual {
 public:
  // The base's quaternion is x[3, 7) and its rotation tangent columns [3, 6) (MultibodyState).
  FinalOrientationConstraint(int ndx, int nu, const Quat& final_orientation);
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  Quat final_;
};

}  // namespace mato::wholebody
