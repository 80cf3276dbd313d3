#pragma once
// A WholeBodyProblem as the augmented-Lagrangian loop of mato::ocp sees it
// (mato/ocp/constrained_problem.hpp): every node's KnotConstraints are its rows, and the
// anchors of the foothold's proximal rows are the stance feet's Baumgarte anchors, held where
// each foot touched down in the iterate (WholeBodyProblem::hold_feet_at_touchdown): contact is a
// fixed point, never a pull towards a reference foothold. With force_step rows the neighbour
// forces those rows compare against are anchors too, held at the iterate's stance forces
// (WholeBodyProblem::hold_neighbour_forces). Anchors are in m; forces count in body weights
// (the rows' unit), so the loop's anchor tolerance of 2e-3 is 2 mm or 0.2 % of body weight.
#include <optional>
#include <vector>

#include "mato/ocp/constrained_problem.hpp"
#include "mato/wholebody/knot_constraints.hpp"
#include "mato/wholebody/wholebody_problem.hpp"

namespace mato::wholebody {

// One node's KnotConstraints, evaluated into its WholeBodyData.
class KnotRows final : public ocp::NodeConstraints {
 public:
  explicit KnotRows(const KnotConstraints& constraints) : constraints_(&constraints) {}

  int size() const override { return constraints_->size(); }
  const std::vector<ocp::ConstraintGroup>& groups() const override {
    return constraints_->groups();
  }
  ocp::ConstraintMultipliers& multipliers() const override { return constraints_->multipliers(); }
  std::vector<double> violations(const ocp::ActionData& data) const override;
  void update_multipliers(const ocp::ActionData& data) const override;

 private:
  const KnotConstraints* constraints_;
};

// Reads and moves the problem's anchors; the problem must outlive it.
class ConstrainedWholeBodyProblem final : public ocp::ConstrainedProblem {
 public:
  explicit ConstrainedWholeBodyProblem(WholeBodyProblem& problem);

  const ocp::ShootingProblem& problem() const override { return problem_->problem(); }
  const ocp::NodeConstraints* constraints(int node) const override;
  void hold_anchors(const std::vector<VecX>& xs, const std::vector<VecX>& us) override;
  double anchor_offset(const std::vector<VecX>& xs, const std::vector<VecX>& us) const override;
  // Per contact node, its anchors stacked: 3 per stance foot, then with force_step rows 3 per
  // stance foot for the previous and 3 for the next neighbour force.
  std::vector<VecX> anchors() const override;
  void restore_anchors(const std::vector<VecX>& anchors) override;

 private:
  WholeBodyProblem* problem_;
  std::vector<std::optional<KnotRows>> rows_;  // per node, running then terminal
};

}  // namespace mato::wholebody
