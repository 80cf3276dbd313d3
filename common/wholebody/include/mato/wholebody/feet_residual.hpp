#pragma once
// The feet tracking residual of Psi_wbd: each foot frame's origin X_j(q) - p_ref_j, legs stacked
// (3 rows each, leg order), over the configuration columns. Which feet count (swing, stance,
// landing) is the weights' business (knot_cost.hpp), not the residual's.
#include <array>
#include <memory>

#include "mato/model/model.hpp"
#include "mato/motion/legs.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/knot_shared.hpp"

namespace mato::wholebody {

class FeetResidual final : public ocp::Residual {
 public:
  FeetResidual(std::shared_ptr<const model::Model> model,
               std::array<model::FrameIndex, kNumLegs> feet, int nu, motion::LegVectors targets);
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  std::shared_ptr<const model::Model> model_;
  std::array<model::FrameIndex, kNumLegs> feet_;
  motion::LegVectors targets_;
};

}  // namespace mato::wholebody
