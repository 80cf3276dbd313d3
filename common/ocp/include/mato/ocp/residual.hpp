#pragma once
// A residual r(x, u) of one node and its Jacobians, the part of a cost term (cost_sum.hpp) that
// knows the problem; the activation (activation.hpp) says what the term makes of it. Residuals
// are immutable and shared like action models; each evaluation writes into a ResidualData made
// once per node by create_data.
//
// Jacobians are taken in the state's tangent space. A residual names the tangent columns it
// depends on, [x_offset, x_offset + x_size), and whether it depends on u, so that Rx holds only
// those columns and a cost sum's products skip the zero ones (a joint-angle residual is 12 of a
// floating base's 36 columns, a control residual none).
//
// What the terms of one node share in an evaluation (e.g. the kinematics of its state, computed
// once for all of them) is a SharedData the node derives and fills before evaluating them; a
// residual reads it through the pointer its data was created with.
#include <memory>

#include "mato/ocp/state.hpp"

namespace mato::ocp {

struct SharedData {
  virtual ~SharedData() = default;
};

class Residual;

struct ResidualData {
  ResidualData(const Residual& residual, SharedData* shared);
  virtual ~ResidualData() = default;

  SharedData* shared;  // the node's shared data (null when the residual needs none)
  VecX r;              // nr
  MatX Rx;             // nr x x_size: dr / d(dx) over the residual's tangent columns
  MatX Ru;             // nr x nu, or nr x 0 for a residual that does not depend on u
};

class Residual {
 public:
  // The tangent columns a residual depends on.
  struct Columns {
    int offset = 0;
    int size = 0;
  };
  // nr rows over a node with tangent dimension ndx and nu controls.
  Residual(int nr, int ndx, int nu, Columns x_columns, bool uses_u);
  virtual ~Residual() = default;

  int nr() const { return nr_; }
  int ndx() const { return ndx_; }
  int nu() const { return nu_; }
  const Columns& x_columns() const { return x_columns_; }
  bool uses_u() const { return uses_u_; }

  // A workspace sized for this residual (derived residuals may fill constant Jacobian entries).
  virtual std::unique_ptr<ResidualData> create_data(SharedData* shared) const;
  // r at (x, u).
  virtual void calc(ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const = 0;
  // r, Rx and Ru at (x, u); does not rely on an earlier calc.
  virtual void calc_diff(ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const = 0;

 private:
  int nr_, ndx_, nu_;
  Columns x_columns_;
  bool uses_u_;
};

// r = x[first, first + n) - target for n coordinates of x that are Euclidean, so that their
// tangent columns are the block [column, column + n) and Rx = I (a velocity, joint angles).
class CoordinateResidual final : public Residual {
 public:
  CoordinateResidual(int ndx, int nu, int first, int column, VecX target);
  std::unique_ptr<ResidualData> create_data(SharedData* shared) const override;
  void calc(ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;

 private:
  int first_;
  VecX target_;
};

// r = u: control regularisation, and with a barrier activation the control bounds.
class ControlResidual final : public Residual {
 public:
  ControlResidual(int ndx, int nu);
  std::unique_ptr<ResidualData> create_data(SharedData* shared) const override;
  void calc(ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ResidualData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
};

}  // namespace mato::ocp
