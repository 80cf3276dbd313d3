#include "mato/ocp/action_model.hpp"

#include "mato/core/error.hpp"

namespace mato::ocp {

ActionData::ActionData(int nx, int ndx, int nu)
    : xnext(VecX::Zero(nx)), Fx(MatX::Zero(ndx, ndx)), Fu(MatX::Zero(ndx, nu)), Lx(VecX::Zero(ndx)),
      Lu(VecX::Zero(nu)), Lxx(MatX::Zero(ndx, ndx)), Luu(MatX::Zero(nu, nu)),
      Lxu(MatX::Zero(ndx, nu)) {}

ActionModel::ActionModel(std::shared_ptr<const State> state, int nu)
    : state_(std::move(state)), nu_(nu) {
  ensure(state_ != nullptr, "ActionModel: state must not be null");
  ensure(nu >= 0, "ActionModel: nu must be >= 0, got {}", nu);
}

std::unique_ptr<ActionData> ActionModel::create_data() const {
  return std::make_unique<ActionData>(state_->nx(), state_->ndx(), nu_);
}

}  // namespace mato::ocp
