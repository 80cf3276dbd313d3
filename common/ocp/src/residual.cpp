#include "mato/ocp/residual.hpp"

#include "mato/core/error.hpp"

namespace mato::ocp {

ResidualData::ResidualData(const Residual& residual, SharedData* shared_data)
    : shared(shared_data), r(VecX::Zero(residual.nr())),
      Rx(MatX::Zero(residual.nr(), residual.x_columns().size)),
      Ru(MatX::Zero(residual.nr(), residual.uses_u() ? residual.nu() : 0)) {}

Residual::Residual(int nr, int ndx, int nu, Columns x_columns, bool uses_u)
    : nr_(nr), ndx_(ndx), nu_(nu), x_columns_(x_columns), uses_u_(uses_u) {
  ensure(nr >= 0 && ndx >= 0 && nu >= 0, "Residual: sizes must be >= 0 (nr {}, ndx {}, nu {})", nr,
         ndx, nu);
  ensure(x_columns.offset >= 0 && x_columns.size >= 0 && x_columns.offset + x_columns.size <= ndx,
         "Residual: tangent columns [{}, {}) outside [0, {})", x_columns.offset,
         x_columns.offset + x_columns.size, ndx);
}

std::unique_ptr<ResidualData> Residual::create_data(SharedData* shared) const {
  return std::make_unique<ResidualData>(*this, shared);
}

CoordinateResidual::CoordinateResidual(int ndx, int nu, int first, int column, VecX target)
    : Residual(static_cast<int>(target.size()), ndx, nu, {column, static_cast<int>(target.size())},
               false),
      first_(first), target_(std::move(target)) {
  ensure(first >= 0, "CoordinateResidual: first coordinate {} < 0", first);
}

std::unique_ptr<ResidualData> CoordinateResidual::create_data(SharedData* shared) const {
  auto data = Residual::create_data(shared);
  data->Rx.setIdentity();
  return data;
}

void CoordinateResidual::calc(ResidualData& data, const ConstVecRef& x, const ConstVecRef&) const {
  data.r = x.segment(first_, nr()) - target_;
}

void CoordinateResidual::calc_diff(ResidualData& data, const ConstVecRef& x,
                                   const ConstVecRef& u) const {
  calc(data, x, u);  // Rx = I since create_data
}

ControlResidual::ControlResidual(int ndx, int nu) : Residual(nu, ndx, nu, {0, 0}, true) {}

std::unique_ptr<ResidualData> ControlResidual::create_data(SharedData* shared) const {
  auto data = Residual::create_data(shared);
  data->Ru.setIdentity();
  return data;
}

void ControlResidual::calc(ResidualData& data, const ConstVecRef&, const ConstVecRef& u) const {
  data.r = u;
}

void ControlResidual::calc_diff(ResidualData& data, const ConstVecRef&,
                                const ConstVecRef& u) const {
  data.r = u;  // Ru = I since create_data
}

}  // namespace mato::ocp
