#pragma once
// What the cost and constraint terms of one knot share in an evaluation (an ocp::SharedData,
// residual.hpp): the kinematics of the knot's state, computed once for all of its residuals, the
// contact forces (or impulses) of its stance legs with their derivatives, and for the constraint
// terms the contact dynamics' anchors and the stance feet's d(J v)/dq. The knot cost
// (knot_cost.hpp) computes the kinematics before evaluating its terms; the node's action model
// points the rest at its own workspace, and its constraints (knot_constraints.hpp) are evaluated
// after the cost on the same data. A test of one residual fills it with update_knot_shared.
#include <span>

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
  // The contact dynamics' anchors of the stance legs, in leg order (running knots; the foothold
  // rows read them).
  std::span<const Vec3> anchors;
  // The previous iterate's forces of the same legs at the running knots before and after this
  // one, in leg order (running knots with force_step rows; zero where a leg has no neighbour).
  std::span<const Vec3> previous_forces;
  std::span<const Vec3> next_forces;
  // The stance feet's d(J v)/dq, 3 rows per stance leg in leg order x nv
  // (model::DerivativeData::dvc_dq after the node's derivatives; the stance_speed rows read it).
  const MatX* contact_dv_dq = nullptr;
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
