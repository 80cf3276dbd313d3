#pragma once
// Constraint term (knot_constraints.hpp) `stance_speed`: every stance foot (nearly) at rest at the
// knot's own state, each component of its velocity within a band, +-(J(q) v)_i / 1 m/s - band
// <= 0 (6 rows per stance leg, leg order: +x, +y, +z, -x, -y, -z). J is the foot frame origin's
// point Jacobian (model::frame_point_jacobian on KnotShared's kinematics).
//
// calc takes J from model::frame_point_jacobian on KnotShared's kinematics; calc_diff takes the
// value and d(J v)/dv from the stance feet's contact Jacobian KnotShared::contact_J and
// d(J v)/dq from KnotShared::contact_dv_dq (model::DerivativeData::Jc, dvc_dq).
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
