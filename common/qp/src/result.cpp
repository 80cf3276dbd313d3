#include "mato/qp/result.hpp"

#include <algorithm>

#include <spdlog/fmt/fmt.h>

namespace mato::qp {

void ActiveSet::resize(int num_variables, int num_constraints) {
  rows.assign(static_cast<std::size_t>(num_constraints), Side::Inactive);
  vars.assign(static_cast<std::size_t>(num_variables), Side::Inactive);
}

void ActiveSet::clear() {
  std::fill(rows.begin(), rows.end(), Side::Inactive);
  std::fill(vars.begin(), vars.end(), Side::Inactive);
}

int ActiveSet::count() const {
  const auto active = [](Side s) { return s != Side::Inactive; };
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), active) +
                          std::count_if(vars.begin(), vars.end(), active));
}

Result::Result(int num_variables, int num_constraints) { resize(num_variables, num_constraints); }

void Result::resize(int num_variables, int num_constraints) {
  x = VecX::Zero(num_variables);
  y = VecX::Zero(num_constraints);
  z = VecX::Zero(num_variables);
  active.resize(num_variables, num_constraints);
}

const char* to_string(Status status) {
  switch (status) {
    case Status::Solved: return "solved";
    case Status::PrimalInfeasible: return "primal infeasible";
    case Status::DualInfeasible: return "dual infeasible (unbounded)";
    case Status::IterationLimit: return "iteration limit";
    case Status::InvalidInput: return "invalid input";
  }
  return "unknown status";
}

namespace {

std::string element(const InputIssue& issue) {
  if (issue.row >= 0 && issue.col >= 0)
    return fmt::format("{}({}, {})", issue.field, issue.row, issue.col);
  if (issue.row >= 0) return fmt::format("{}({})", issue.field, issue.row);
  return issue.field;
}

std::string explain(const InputIssue& issue) {
  using Kind = InputIssue::Kind;
  switch (issue.kind) {
    case Kind::None: return "no issue recorded";
    case Kind::Size: return fmt::format("{} has the wrong size", element(issue));
    case Kind::NotFinite: return fmt::format("{} is not finite", element(issue));
    case Kind::EmptyInterval:
      return fmt::format("{} is an empty interval (lower bound above upper bound)", element(issue));
    case Kind::NotSymmetric:
      return fmt::format("{} differs from its transpose element", element(issue));
    case Kind::NotConvex:
      return fmt::format("P is not positive semidefinite (Cholesky breaks down at variable {})",
                         issue.row);
    case Kind::BadSetting: return fmt::format("{} is out of range", issue.field);
  }
  return "unknown issue";
}

}  // namespace

std::string describe(const Result& result) {
  switch (result.status) {
    case Status::InvalidInput: return "invalid input: " + explain(result.issue);
    case Status::Solved:
      return fmt::format("solved in {} iterations, objective {:.9g}{}", result.iterations,
                         result.objective,
                         result.regularization > 0.0
                             ? fmt::format(" ({} proximal iterations, delta {:.1e})",
                                           result.proximal_iterations, result.regularization)
                             : std::string());
    default:
      return fmt::format("{} after {} iterations", to_string(result.status), result.iterations);
  }
}

}  // namespace mato::qp
