#include "mato/wholebody/torque_speed_constraint.hpp"

#include "constraint_support.hpp"

namespace mato::wholebody {

namespace {

int count_lines(const std::array<std::optional<model::TorqueSpeedLine>, kNumJoints>& lines) {
  int n = 0;
  for (const auto& l : lines) n += l ? 1 : 0;
  return n;
}

constexpr std::array<std::array<double, 2>, 4> kFaces{
    {{1.0, 1.0}, {1.0, -1.0}, {-1.0, 1.0}, {-1.0, -1.0}}};

}  // namespace

TorqueSpeedConstraint::TorqueSpeedConstraint(
    std::shared_ptr<const model::Model> model,
    const std::array<std::optional<model::TorqueSpeedLine>, kNumJoints>& lines)
    : ocp::Residual(4 * count_lines(lines), 2 * model->nv, model->nv - 6,
                    {model->nv + 6, model->nv - 6}, true),
      model_(std::move(model)) {
  ensure(model_->nv - 6 == kNumJoints, "TorqueSpeedConstraint: {} joints, expected {}",
         model_->nv - 6, kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    const auto& line = lines[static_cast<std::size_t>(j)];
    if (!line) continue;
    ensure(line->stall_torque > 0.0 && line->no_load_speed > 0.0,
           "TorqueSpeedConstraint: joint {} has stall torque {} and no-load speed {}", j,
           line->stall_torque, line->no_load_speed);
    lines_.push_back({j, line->stall_torque, line->stall_torque / line->no_load_speed});
  }
}

std::unique_ptr<ocp::ResidualData> TorqueSpeedConstraint::create_data(
    ocp::SharedData* shared) const {
  auto data = ocp::Residual::create_data(shared);
  int row = 0;
  for (const Line& line : lines_) {
    for (const auto& [s1, s2] : kFaces) {
      data->Ru(row, line.joint) = s1 / line.stall;
      data->Rx(row, line.joint) = s2 * line.k / line.stall;
      ++row;
    }
  }
  return data;
}

void TorqueSpeedConstraint::calc(ocp::ResidualData& data, const ConstVecRef& x,
                                 const ConstVecRef& u) const {
  const int first_speed = model_->nq + 6;
  int row = 0;
  for (const Line& line : lines_) {
    const double tau = u[line.joint], w = x[first_speed + line.joint];
    for (const auto& [s1, s2] : kFaces) {
      data.r[row++] = (s1 * tau + s2 * line.k * w - line.stall) / line.stall;
    }
  }
}

void TorqueSpeedConstraint::calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                                      const ConstVecRef& u) const {
  calc(data, x, u);  // Rx, Ru constant since create_data
}

}  // namespace mato::wholebody
