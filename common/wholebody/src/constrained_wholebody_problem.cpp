#include "mato/wholebody/constrained_wholebody_problem.hpp"

#include <algorithm>

#include "mato/core/error.hpp"
#include "mato/wholebody/wholebody_actions.hpp"

namespace mato::wholebody {

namespace {

const ocp::ConstraintSetData& work_of(const ocp::ActionData& data) {
  return *static_cast<const WholeBodyData&>(data).constraint_work;
}

}  // namespace

std::vector<double> KnotRows::violations(const ocp::ActionData& data) const {
  return constraints_->violations(work_of(data));
}

void KnotRows::update_multipliers(const ocp::ActionData& data) const {
  constraints_->update_multipliers(work_of(data));
}

ConstrainedWholeBodyProblem::ConstrainedWholeBodyProblem(WholeBodyProblem& problem)
    : problem_(&problem) {
  const ocp::ShootingProblem& p = problem.problem();
  rows_.resize(static_cast<std::size_t>(p.horizon() + 1));
  for (int t = 0; t <= p.horizon(); ++t) {
    const ocp::ActionModel& model = t < p.horizon() ? p.running(t) : p.terminal();
    if (const KnotConstraints* c = knot_constraints(model)) {
      rows_[static_cast<std::size_t>(t)].emplace(*c);
    }
  }
}

const ocp::NodeConstraints* ConstrainedWholeBodyProblem::constraints(int node) const {
  const auto& rows = rows_.at(static_cast<std::size_t>(node));
  return rows ? &*rows : nullptr;
}

void ConstrainedWholeBodyProblem::hold_anchors(const std::vector<VecX>& xs,
                                               const std::vector<VecX>& us) {
  problem_->hold_feet_at_touchdown(xs);
  // The forces need the controls too.
  if (us.size() + 1 == xs.size()) problem_->hold_neighbour_forces(xs, us);
}

double ConstrainedWholeBodyProblem::anchor_offset(const std::vector<VecX>& xs,
                                                  const std::vector<VecX>& us) const {
  const double forces = us.size() + 1 == xs.size() ? problem_->neighbour_force_offset(xs, us) : 0.0;
  return std::max(problem_->anchor_offset(xs), forces / problem_->body_weight());
}

std::vector<VecX> ConstrainedWholeBodyProblem::anchors() const {
  const std::vector<std::vector<Vec3>> per_node = problem_->anchors();
  std::vector<VecX> out;
  out.reserve(per_node.size());
  for (const std::vector<Vec3>& feet : per_node) {
    VecX stacked(3 * static_cast<Eigen::Index>(feet.size()));
    for (std::size_t c = 0; c < feet.size(); ++c) {
      stacked.segment<3>(3 * static_cast<Eigen::Index>(c)) = feet[c];
    }
    out.push_back(std::move(stacked));
  }
  return out;
}

void ConstrainedWholeBodyProblem::restore_anchors(const std::vector<VecX>& anchors) {
  std::vector<std::vector<Vec3>> per_node;
  per_node.reserve(anchors.size());
  for (const VecX& stacked : anchors) {
    ensure(stacked.size() % 3 == 0, "restore_anchors: {} entries is not 3 per Vec3",
           stacked.size());
    std::vector<Vec3>& feet = per_node.emplace_back();
    for (Eigen::Index c = 0; c < stacked.size() / 3; ++c) feet.push_back(stacked.segment<3>(3 * c));
  }
  problem_->restore_anchors(per_node);
}

}  // namespace mato::wholebody
