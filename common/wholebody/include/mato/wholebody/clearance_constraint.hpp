#pragma once
// Constraint term (knot_constraints.hpp) `clearance`: every swing foot's sphere at or above the
// terrain, -(d(p) - clearance) / 0.1 m <= 0, d the signed distance of the foot sphere (centre
// p, the foot frame's origin) to the terrain's solids (faces and the edges of gaps, boxes and
// ramps). Where there is no terrain at all the row is -1 (free). Rows over the configuration
// columns, through the foot's point Jacobian (KnotShared's kinematics).
#include <array>
#include <memory>
#include <vector>

#include "mato/model/model.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/terrain.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class ClearanceConstraint final : public ocp::Residual {
 public:
  // legs: one row per leg set, in leg order; clearance: per leg, m.
  ClearanceConstraint(std::shared_ptr<const model::Model> model,
                      std::array<model::FrameIndex, kNumLegs> feet, int nu,
                      const motion::ContactSet& legs,
                      std::shared_ptr<const motion::Terrain> terrain, double foot_radius,
                      const std::array<double, kNumLegs>& clearance);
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
  std::array<double, kNumLegs> clearance_;
};

}  // namespace mato::wholebody
