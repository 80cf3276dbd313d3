#pragma once
// Constraint term (knot_constraints.hpp) `friction` / `impulse_friction`: per contact leg, the
// five rows a_i . f / unit <= 0 of the pyramid inscribed in the Coulomb cone |f_t| <= mu f_n
// about its terrain normal, -n . f <= 0 and +-t_k . f - (mu / sqrt 2) n . f <= 0 (4c-4d). f
// is the leg's contact force (running knots, unit = body weight) or touchdown impulse (impact
// knots, unit = body weight x dt), read from KnotShared with its derivatives through the
// contact or impulse dynamics: the rows depend on every state column and on u.
#include <array>
#include <vector>

#include "mato/motion/legs.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class FrictionConstraint final : public ocp::Residual {
 public:
  // contacts: the legs carrying lambda, in leg order; unit: N or N s.
  FrictionConstraint(int ndx, int nu, const motion::ContactSet& contacts,
                     const std::array<Vec3, kNumLegs>& normals, double friction, double unit);
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  std::vector<Vec3> rows_;  // 5 per contact
  double unit_;
};

}  // namespace mato::wholebody
