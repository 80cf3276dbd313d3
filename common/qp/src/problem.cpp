#include "mato/qp/problem.hpp"

#include <limits>

namespace mato::qp {

Problem::Problem(int num_variables, int num_constraints)
    : P(MatX::Zero(num_variables, num_variables)), q(VecX::Zero(num_variables)),
      C(MatX::Zero(num_constraints, num_variables)),
      l(VecX::Constant(num_constraints, -std::numeric_limits<double>::infinity())),
      u(VecX::Constant(num_constraints, std::numeric_limits<double>::infinity())),
      x_min(VecX::Constant(num_variables, -std::numeric_limits<double>::infinity())),
      x_max(VecX::Constant(num_variables, std::numeric_limits<double>::infinity())) {}

}  // namespace mato::qp
