#pragma once
// Residuals on the contact forces of a running knot's stance legs, read from KnotShared with
// their derivatives through the contact dynamics (d lambda / d(x, u)): the friction pyramid rows
// (a barrier activation keeps them >= 0) and the forces' offset from CEN's.
#include <array>
#include <memory>
#include <vector>

#include "mato/model/model.hpp"
#include "mato/motion/legs.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/knot_shared.hpp"

namespace mato::wholebody {

// Per stance foot, the five rows c_i . f of the pyramid n . f >= 0, mu n . f -+ t_i . f >= 0
// around its terrain normal (5 rows per stance leg, leg order).
class FrictionPyramidResidual final : public ocp::Residual {
 public:
  FrictionPyramidResidual(int ndx, int nu, const motion::ContactSet& stance,
                          const std::array<Vec3, kNumLegs>& normals, double friction);
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  std::vector<Vec3> rows_;  // 5 per stance leg
};

// r = f_j - target_j for each stance leg (3 rows each, leg order).
class ContactForceResidual final : public ocp::Residual {
 public:
  ContactForceResidual(int ndx, int nu, const motion::ContactSet& stance,
                       const motion::LegVectors& targets);
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  VecX target_;  // 3 per stance leg
};

}  // namespace mato::wholebody
