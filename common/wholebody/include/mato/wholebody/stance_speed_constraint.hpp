#pragma once
// Constraint term (knot_constraints.hpp) `stance_speed`: every stance foot (nearly) at rest at the
// knot's own state, each component of its velocity within a band, +-(J(q) v)_i / 1 m/s - band
// <= 0 (6 rows per stance leg, leg order: +x, +y, +z, -x, -y, -z). J is the foot frame origin's
// point Jacobian (model::frame_point_jacobian on KnotShared's kinematics).
//
// Value and derivative are one function: both compute J v from the same J, and the derivative
// is d(J v)/dq = KnotShared::contact_dv_dq (model::frame_point_derivatives, which the node's
// contact derivatives or its own kinematics derivatives leave) and d(J v)/dv = J. Taking the
// v-columns and the value in calc_diff from the contact dynamics' Jc instead (as the rows once
// did) differs from calc's J v by rounding only, but it made calc and calc_diff evaluate two
// computations of the rows; now a term's check against finite differences of calc is a check
// of what the solver differentiates.
#include <array>
#include <memory>
#include <vector>

#include "mato/model/model.hpp"
#include "mato/motion/legs.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class StanceSpeedConstraint final : public ocp::Residual {
 public:
  // contacts: the stance legs (the contact derivatives' order); band: m/s, > 0.
  StanceSpeedConstraint(std::shared_ptr<const model::Model> model,
                        std::array<model::FrameIndex, kNumLegs> feet, int nu,
                        const motion::ContactSet& contacts, double band);
  std::unique_ptr<ocp::ResidualData> create_data(ocp::SharedData* shared) const override;
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  template <bool Diff> void compute(ocp::ResidualData& data, const ConstVecRef& x) const;

  std::shared_ptr<const model::Model> model_;
  std::array<model::FrameIndex, kNumLegs> feet_;
  std::vector<int> legs_;
  double band_;
};

}  // namespace mato::wholebody
