#pragma once
// A constraint term (constraint_set.hpp) that keeps a slice of the state or of the controls in
// a box: for each coordinate z_i of the slice, the two rows
//
//   (z_i - upper_i) / scale_i <= 0   and   (lower_i - z_i) / scale_i <= 0
//
// in that order, so a row value of 0.01 is 1 % of the coordinate's scale. A state slice is n
// Euclidean coordinates x[first, first + n) whose tangent columns are [column, column + n) (joint
// angles, velocities); a control slice is u[first, first + n). The Jacobian is constant
// (+-1 / scale_i), set when the data is made. One class for every box bound; the constraint set
// names each use (a joint-limit, a speed-limit and a torque-limit term, say).
#include <memory>

#include "mato/ocp/residual.hpp"

namespace mato::ocp {

class BoundConstraint final : public Residual {
 public:
  enum class Over { State, Control };
  struct Slice {
    Over over = Over::State;
    int first = 0;   // the slice's first coordinate in x (or u)
    int column = 0;  // its first tangent column (state slices; ignored for controls)
  };
  // 2 n rows over a node with tangent dimension ndx and nu controls; n = lower.size(). Each
  // lower_i <= upper_i, each scale_i > 0 and finite, the slice inside x's tangent or u.
  BoundConstraint(int ndx, int nu, Slice slice, VecX lower, VecX upper, VecX scale);

  const VecX& lower() const { return lower_; }
  const VecX& upper() const { return upper_; }
  const VecX& scale() const { return scale_; }

  std::unique_ptr<ResidualData> create_data(SharedData* shared) const override;
  void calc(ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;

 private:
  Slice slice_;
  VecX lower_, upper_, scale_;
};

}  // namespace mato::ocp
