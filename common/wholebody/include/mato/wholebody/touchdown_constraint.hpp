#pragma once
// Constraint term (knot_constraints.hpp) `touchdown`, an equality at impact knots: every landing
// foot's sphere on the terrain surface, d(p) / 0.1 m = 0 (d the sphere's signed distance to the
// terrain's solids, as for clearance). A landing foot over a gap (or with no terrain at all) has
// no surface to move to: its row is 0 (CEN places footholds on supported terrain, and mato check
// reports a foot that lands in the air). Rows over the configuration columns.
#include <array>
#include <memory>
#include <vector>

#include "mato/model/model.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/terrain.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class TouchdownConstraint final : public ocp::Residual {
 public:
  // landing: one row per landing leg, in leg order.
  TouchdownConstraint(std::shared_ptr<const model::Model> model,
                      std::array<model::FrameIndex, kNumLegs> feet, int nu,
                      const motion::ContactSet& landing,
                      std::shared_ptr<const motion::Terrain> terrain, double foot_radius);
  std::unique_ptr<ocp::ResidualData> create_data(ocp::SharedData* shared) const override;
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  template <bool Diff> void compute(ocp::ResidualData& data) const;

  std::shared_ptr<const model::Model> model_;
  std::array<model::FrameIndex, kNumLegs> feet_;
  std::vector<int> legs_;
  std::shared_ptr<const motion::Terrain> terrain_;
  double foot_radius_;
};

}  // namespace mato::wholebody
