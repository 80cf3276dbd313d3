#pragma once
// Constraint term (knot_constraints.hpp) `torque_speed`, running knots: the motor's torque-speed
// line of each joint that has one in the robot YAML, |tau| + (stall / no_load) |w| <= stall, as
// its four linear faces (s1 tau + s2 k w - stall) / stall <= 0, (s1, s2) = (+,+), (+,-), (-,+),
// (-,-), k = stall / no_load. Over u and the joints' velocity columns; its Jacobian is
// constant, set when its data is made.
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "mato/model/model.hpp"
#include "mato/model/robot_config.hpp"
#include "mato/motion/legs.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

class TorqueSpeedConstraint final : public ocp::Residual {
 public:
  // nu = nv - 6; lines: per joint (absent: no rows for that joint).
  TorqueSpeedConstraint(std::shared_ptr<const model::Model> model,
                        const std::array<std::optional<model::TorqueSpeedLine>, kNumJoints>& lines);
  std::unique_ptr<ocp::ResidualData> create_data(ocp::SharedData* shared) const override;
  void calc(ocp::ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ResidualData& data, const ConstVecRef& x,
                 const ConstVecRef& u) const override;

 private:
  struct Line {
    int joint;
    double stall, k;  // N m, N m s / rad
  };
  std::shared_ptr<const model::Model> model_;
  std::vector<Line> lines_;
};

}  // namespace mato::wholebody
