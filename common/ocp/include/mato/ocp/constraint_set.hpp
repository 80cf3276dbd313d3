#pragma once
// A node's constraint rows as a set of named terms, the constraint counterpart of CostSum
// (cost_sum.hpp): each term is a Residual (residual.hpp) whose rows are g(x, u) = 0 (equality),
// <= 0 (inequality) or a proximal equality (node_constraints.hpp), so a constraint is written,
// and checked against finite differences (derivative_check.hpp), exactly like a cost residual.
//
// The set stacks its terms' rows in the order they were added: term k's rows are one group
// (ConstraintGroup, named like the term) at the offset of the rows before it. Its evaluation
// writes g and, for derivatives, the stacked Jacobians Gx (rows x ndx) and Gu (rows x nu) that
// the augmented-Lagrangian arithmetic (constraint_penalty.hpp) consumes. Each term fills only
// the tangent columns it declares (Residual::x_columns); the others stay zero from
// create_data, so an evaluation writes no more than the terms' own blocks and allocates nothing.
//
// Every inequality row can be tightened by a margin, g + margin <= 0, so that an iterate
// accepted at a violation up to the solver's tolerance still meets the true bound.
//
// Like a CostSum, a ConstraintSet is immutable once built and shared by copies of the node; its
// multipliers live in a block (ConstraintMultipliers) that the outer loop writes between solves.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mato/ocp/action_model.hpp"
#include "mato/ocp/node_constraints.hpp"
#include "mato/ocp/residual.hpp"

namespace mato::ocp {

struct ConstraintTerm {
  std::string name;
  std::shared_ptr<const Residual> residual;
  ConstraintKind kind = ConstraintKind::Inequality;
};

struct ConstraintSetData {
  std::vector<std::unique_ptr<ResidualData>> terms;  // in the order of ConstraintSet::terms()
  VecX g;                                            // rows
  MatX Gx;                                           // rows x ndx
  MatX Gu;                                           // rows x nu (no columns for nu = 0)
};

class ConstraintSet {
 public:
  ConstraintSet(int ndx, int nu, double margin = 0.0);

  int ndx() const { return ndx_; }
  int nu() const { return nu_; }
  double margin() const { return margin_; }
  // Adds a term (mato::Error on a repeated name, no rows, or sizes that do not fit).
  void add(std::string name, std::shared_ptr<const Residual> residual, ConstraintKind kind);
  const std::vector<ConstraintTerm>& terms() const { return terms_; }
  // The term's position in terms(), or -1.
  int find(std::string_view name) const;

  int size() const { return rows_; }
  // One group per term, in the order of terms().
  const std::vector<ConstraintGroup>& groups() const { return groups_; }
  // The kind of every row.
  const std::vector<ConstraintKind>& row_kinds() const { return row_kind_; }
  // The block the loop updates between solves (shared by copies of this set); sized by add.
  ConstraintMultipliers& multipliers() const { return *multipliers_; }

  // `shared`: what the terms read (residual.hpp), filled by the node before each evaluation.
  ConstraintSetData create_data(SharedData* shared = nullptr) const;
  // g at (x, u).
  void calc(ConstraintSetData& data, const ConstVecRef& x, const ConstVecRef& u) const;
  // g, Gx and Gu at (x, u); does not rely on an earlier calc.
  void calc_diff(ConstraintSetData& data, const ConstVecRef& x, const ConstVecRef& u) const;

  // The augmented-Lagrangian term of the rows in data.g (after calc or calc_diff).
  double penalty_value(const ConstraintSetData& data) const;
  // Adds its gradient and Gauss-Newton Hessian to out's Lx, Lxx (and Lu, Luu, Lxu when nu > 0),
  // after calc_diff.
  void add_penalty_derivatives(const ConstraintSetData& data, ActionData& out) const;
  // The largest violation of each group at data.g, in the order of groups().
  std::vector<double> violations(const ConstraintSetData& data) const;
  // lambda <- lambda + rho g (equalities), max(0, lambda + rho g) (inequalities) at data.g.
  void update_multipliers(const ConstraintSetData& data) const;

 private:
  void tighten(ConstraintSetData& data) const;

  int ndx_, nu_;
  double margin_;
  std::vector<ConstraintTerm> terms_;
  std::vector<ConstraintGroup> groups_;
  std::vector<ConstraintKind> row_kind_;
  int rows_ = 0;
  std::shared_ptr<ConstraintMultipliers> multipliers_;
};

}  // namespace mato::ocp
