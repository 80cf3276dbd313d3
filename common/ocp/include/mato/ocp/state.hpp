#pragma once
// The state space of an optimal-control problem: a manifold of dimension ndx embedded in R^nx.
//
// A solver never adds or subtracts states directly: it moves along tangent vectors with
// integrate (x (+) dx) and measures between states with difference (x1 (-) x0, the dx such that
// x0 (+) dx = x1). Euclidean states have nx = ndx; a state with a unit quaternion inside x (a
// floating base, mato::wholebody::MultibodyState) has nx = ndx + 1.
#include <Eigen/Core>

#include "mato/core/types.hpp"

namespace mato::ocp {

using ConstVecRef = Eigen::Ref<const Eigen::VectorXd>;
using VecRef = Eigen::Ref<Eigen::VectorXd>;
using MatRef = Eigen::Ref<Eigen::MatrixXd>;

class State {
 public:
  State(int nx, int ndx);
  virtual ~State() = default;

  int nx() const { return nx_; }
  int ndx() const { return ndx_; }

  // A valid point of the manifold (the origin for vectors, a neutral pose for a floating base).
  virtual VecX neutral() const = 0;
  // out = x (+) dx.
  virtual void integrate(const ConstVecRef& x, const ConstVecRef& dx, VecRef out) const = 0;
  // out = x1 (-) x0, the tangent vector at x0 with x0 (+) out = x1.
  virtual void difference(const ConstVecRef& x0, const ConstVecRef& x1, VecRef out) const = 0;
  // Jacobians of x (+) dx with respect to x (tangent at x -> tangent at x (+) dx) and dx.
  virtual void integrate_jacobians(const ConstVecRef& x, const ConstVecRef& dx, MatRef d_dx_state,
                                   MatRef d_d_dx) const = 0;
  // Jacobians of x1 (-) x0 with respect to x0 and x1 (tangent perturbations of each).
  virtual void difference_jacobians(const ConstVecRef& x0, const ConstVecRef& x1, MatRef d_dx0,
                                    MatRef d_dx1) const = 0;

  // Convenience forms that allocate.
  VecX integrate(const ConstVecRef& x, const ConstVecRef& dx) const;
  VecX difference(const ConstVecRef& x0, const ConstVecRef& x1) const;

 private:
  int nx_;
  int ndx_;
};

// R^n with the usual + and -.
class VectorState final : public State {
 public:
  explicit VectorState(int n);
  using State::difference;
  using State::integrate;
  VecX neutral() const override;
  void integrate(const ConstVecRef& x, const ConstVecRef& dx, VecRef out) const override;
  void difference(const ConstVecRef& x0, const ConstVecRef& x1, VecRef out) const override;
  void integrate_jacobians(const ConstVecRef& x, const ConstVecRef& dx, MatRef d_dx_state,
                           MatRef d_d_dx) const override;
  void difference_jacobians(const ConstVecRef& x0, const ConstVecRef& x1, MatRef d_dx0,
                            MatRef d_dx1) const override;
};

}  // namespace mato::ocp
