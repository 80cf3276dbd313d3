#pragma once
// The constraint rows of one node of a shooting problem, g(x, u) = 0 (equality) or <= 0
// (inequality), grouped by name, as the augmented-Lagrangian loop (augmented_lagrangian.hpp)
// sees them.
//
// The node's action model evaluates the rows in its calc (into its ActionData) and adds, per row
// with multiplier lambda and penalty rho, the Powell-Hestenes-Rockafellar term
//   equality:    lambda g + rho g^2 / 2
//   inequality:  (max(0, lambda + rho g)^2 - lambda^2) / (2 rho)
//   proximal:    proximal_penalty g^2 / 2 (lambda stays 0)
// to its cost. A proximal row is an equality whose target (its anchor) moves between solves
// (ConstrainedProblem::hold_anchors); a multiplier or a growing penalty would freeze the target
// where the first iterate put it, so it keeps a fixed, moderate penalty and its agreement is
// judged by how far the anchors move.
#include <string>
#include <vector>

#include "mato/ocp/action_model.hpp"

namespace mato::ocp {

enum class ConstraintKind { Equality, Inequality, Proximal };

// A named group of consecutive rows.
struct ConstraintGroup {
  std::string name;
  ConstraintKind kind = ConstraintKind::Inequality;
  int offset = 0;
  int size = 0;
};

// Multipliers and penalty of one node's rows. The loop writes them only between solves.
struct ConstraintMultipliers {
  VecX lambda;  // one per row; >= 0 for inequalities, 0 for proximal rows
  double penalty = 1.0;
  double proximal_penalty = 1.0;
};

class NodeConstraints {
 public:
  virtual ~NodeConstraints() = default;

  virtual int size() const = 0;
  virtual const std::vector<ConstraintGroup>& groups() const = 0;
  // The block the loop updates between solves and the node's cost reads during one.
  virtual ConstraintMultipliers& multipliers() const = 0;
  // After the node's calc on `data`: the largest violation of each group (|g| for equalities
  // and proximal rows, max(0, g) for inequalities), in the order of groups().
  virtual std::vector<double> violations(const ActionData& data) const = 0;
  // After the node's calc on `data`: lambda <- lambda + rho g (equalities),
  // max(0, lambda + rho g) (inequalities); proximal rows keep lambda = 0.
  virtual void update_multipliers(const ActionData& data) const = 0;
};

}  // namespace mato::ocp
