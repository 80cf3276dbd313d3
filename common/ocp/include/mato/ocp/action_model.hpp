#pragma once
// One node of a shooting problem: a discrete transition x' = f(x, u) with a stage cost l(x, u)
// (Crocoddyl's action model). Models are immutable after construction and shared between
// solvers and threads; every mutable quantity lives in the ActionData they create.
//
// Derivatives are taken in the tangent spaces of the state (ndx columns for x), so Fx maps a
// tangent perturbation of x to one of x' and Lx, Lxx are the gradient and Hessian with respect
// to a tangent perturbation.
//
// Contract: calc(data, x, u) fills xnext and cost (and whatever the model caches in data);
// calc_diff(data, x, u) may assume that the last calc on `data` was at the same (x, u) and fills
// Fx, Fu, Lx, Lu, Lxx, Luu, Lxu. calc never writes the derivative fields, so a solver can keep
// using them while it evaluates trial points. A terminal model has nu = 0; its xnext is unused.
#include <memory>
#include <string>

#include "mato/ocp/state.hpp"

namespace mato::ocp {

struct ActionData {
  ActionData(int nx, int ndx, int nu);
  virtual ~ActionData() = default;

  VecX xnext;  // nx
  double cost = 0.0;
  MatX Fx, Fu;    // ndx x ndx, ndx x nu
  VecX Lx, Lu;    // ndx, nu
  MatX Lxx, Luu;  // ndx x ndx, nu x nu
  MatX Lxu;       // ndx x nu
};

class ActionModel {
 public:
  ActionModel(std::shared_ptr<const State> state, int nu);
  virtual ~ActionModel() = default;

  const State& state() const { return *state_; }
  const std::shared_ptr<const State>& state_ptr() const { return state_; }
  int nu() const { return nu_; }

  // A workspace for this model (derived models return their derived data).
  virtual std::unique_ptr<ActionData> create_data() const;
  virtual void calc(ActionData& data, const ConstVecRef& x, const ConstVecRef& u) const = 0;
  virtual void calc_diff(ActionData& data, const ConstVecRef& x, const ConstVecRef& u) const = 0;
  // For logs and error messages, e.g. "contact FR+FL" or "impulse FR+FL+HR+HL".
  virtual std::string name() const = 0;

 private:
  std::shared_ptr<const State> state_;
  int nu_;
};

}  // namespace mato::ocp
