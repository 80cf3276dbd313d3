#include "mato/wholebody/final_orientation_constraint.hpp"

#include "constraint_support.hpp"
#include "so3.hpp"

namespace mato::wholebody {

FinalOrientationConstraint::FinalOrientationConstraint(int ndx, int nu,
                                                       const Quat& final_orientation)
    : ocp::Residual(3, ndx, nu, {3, 3}, false), final_(final_orientation) {}

void FinalOrientationConstraint::calc(ocp::ResidualData& data, const ConstVecRef& x,
                                      const ConstVecRef&) const {
  const Mat3 R = Quat(x.segment<4>(3)).normalized().toRotationMatrix();
  data.r = so3::log(R * final_.toRotationMatrix().transpose()) / detail::kAngleUnit;
}

void FinalOrientationConstraint::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                           const ConstVecRef& u) const {
  calc(data, x, u);
  data.Rx = so3::left_jacobian_inverse(data.r * detail::kAngleUnit) / detail::kAngleUnit;
}

}  // namespace mato::wholebody
