#pragma once
// Constraint term (knot_constraints.hpp) `foothold`, proximal rows at the first running knot of
// a stance: each foot that just landed is horizontally where the contact dynamics hold it, its
// Baumgarte anchor: (p - anchor).xy / 0.1 m = 0. The anchors are KnotShared::anchors (one per
// contact leg, in leg order), which the constrained problem moves between solves. Rows over the
// configuration columns.
#include <array>
#include <memory>
#include <vector>

#include "mato/model/model.hpp"
#include "mato/motion/legs.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class FootholdConstraint final : public ocp::Residual {
 public:
  // contacts: the knot's stance legs (the anchors' order); landing: those that just landed
  // (a subset), two rows each.
  FootholdConstraint(std::shared_ptr<const model::Model> model,
                     std::array<model::FrameIndex, kNumLegs> feet, int nu,
                     const motion::ContactSet& contacts, const motion::ContactSet& landing);
  std::unique_ptr<ocp::ResidualData> create_data(ocp::SharedData* shared) const override;
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  template <bool Diff> void compute(ocp::ResidualData& data) const;

  struct Foot {
    int leg;
    int contact;  // its index among the stance legs
  };
  std::shared_ptr<const model::Model> model_;
  std::array<model::FrameIndex, kNumLegs> feet_;
  std::vector<Foot> landed_;
};

}  // namespace mato::wholebody
