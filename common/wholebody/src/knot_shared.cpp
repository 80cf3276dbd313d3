#include "mato/wholebody/knot_shared.hpp"

#include "mato/model/centroidal.hpp"

namespace mato::wholebody {

KnotShared::KnotShared(const model::Model& model)
    : momentum(model), dh_dq(MatX::Zero(6, model.nv)), dh_dv(MatX::Zero(6, model.nv)) {}

// One kinematics pass serves every term: CoM, momentum and the feet's placements (and, for
// derivatives, their Jacobians).
void update_knot_shared(const model::Model& model, model::Data& pin, KnotShared& shared,
                        const ConstVecRef& x, const VecX& lambda) {
  shared.pin = &pin;
  shared.lambda = &lambda;
  shared.lambda_x = nullptr;
  shared.lambda_u = nullptr;
  model::centroidal_momentum(model, pin, x.head(model.nq), x.tail(model.nv));
}

void update_knot_shared(const model::Model& model, model::Data& pin, KnotShared& shared,
                        const ConstVecRef& x, const VecX& lambda, const MatX& lambda_x,
                        const MatX& lambda_u) {
  shared.pin = &pin;
  shared.lambda = &lambda;
  shared.lambda_x = &lambda_x;
  shared.lambda_u = &lambda_u;
  centroidal_momentum_derivatives(model, pin, shared.momentum, x.head(model.nq), x.tail(model.nv),
                                  shared.dh_dq, shared.dh_dv);
}

}  // namespace mato::wholebody
