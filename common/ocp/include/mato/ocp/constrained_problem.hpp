#pragma once
// A shooting problem with constraint rows at some of its nodes (node_constraints.hpp): what the
// augmented-Lagrangian loop solves.
//
// Proximal rows pull towards anchors that the problem moves between solves, to where the new
// iterate puts them (e.g. a contact point held where the iterate touched down); a problem
// without proximal rows keeps the default anchor functions, which do nothing.
#include <vector>

#include "mato/ocp/node_constraints.hpp"
#include "mato/ocp/shooting_problem.hpp"

namespace mato::ocp {

class ConstrainedProblem {
 public:
  virtual ~ConstrainedProblem() = default;

  virtual const ShootingProblem& problem() const = 0;
  // The rows of node t (running node t for t < horizon, the terminal node at t = horizon);
  // null when the node has none.
  virtual const NodeConstraints* constraints(int node) const = 0;

  // Moves the anchors to where the iterate (xs, us) puts them; us may be empty (a guess of
  // states only), and then only anchors that the states alone place move. Only between solves:
  // models are read concurrently during one.
  virtual void hold_anchors(const std::vector<VecX>& /*xs*/, const std::vector<VecX>& /*us*/) {}
  // How far (in the anchors' own unit) the anchors are from where (xs, us) puts them.
  virtual double anchor_offset(const std::vector<VecX>& /*xs*/,
                               const std::vector<VecX>& /*us*/) const {
    return 0.0;
  }
  // The anchors, flattened per node in a layout of the problem's choosing, and putting them back.
  virtual std::vector<VecX> anchors() const { return {}; }
  virtual void restore_anchors(const std::vector<VecX>& /*anchors*/) {}
};

}  // namespace mato::ocp
