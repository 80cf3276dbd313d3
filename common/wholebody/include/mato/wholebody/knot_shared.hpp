#pragma once
// What the cost terms of one knot share in an evaluation (an ocp::SharedData, residual.hpp): the
// kinematics of the knot's state, computed once for all of its residuals, and the contact forces
// of its stance legs with their derivatives (running knots). The knot cost (knot_cost.hpp) fills
// it before evaluating the terms; a test of one residual fills it with update_knot_shared.
#include "mato/model/data.hpp"
#include "mato/model/model.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/centroidal_derivatives.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

struct KnotShared final : ocp::SharedData {
  explicit KnotShared(const model::Model& model);
  // The node's kinematics at q: placements, data.com, data.hg, data.mass; after a derivative
  // update also what frame_point_jacobian needs.
  model::Data* pin = nullptr;
  MomentumDerivativeData momentum;
  MatX dh_dq, dh_dv;  // 6 x nv, after a derivative update
  // Forces of the stance legs in leg order (3 each), d/dx (3 nc x 2 nv) and d/du (3 nc x nu).
  const VecX* lambda = nullptr;
  const MatX* lambda_x = nullptr;
  const MatX* lambda_u = nullptr;
};

// Points `shared` at pin and the forces and computes the kinematics at x = [q; v] into pin
// (centroidal_momentum), for the residuals' values.
void update_knot_shared(const model::Model& model, model::Data& pin, KnotShared& shared,
                        const ConstVecRef& x, const VecX& lambda);
// The same for their derivatives: centroidal_momentum_derivatives (dh_dq, dh_dv), and the
// forces' derivatives.
void update_knot_shared(const model::Model& model, model::Data& pin, KnotShared& shared,
                        const ConstVecRef& x, const VecX& lambda, const MatX& lambda_x,
                        const MatX& lambda_u);

}  // namespace mato::wholebody
