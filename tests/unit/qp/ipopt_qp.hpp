#pragma once
// The reference solver of the tests: a dense QP handed to Ipopt (interior point, MUMPS) through
// a small TNLP, with bounds neither relaxed nor shifted.
#include <string>

#include "mato/qp/problem.hpp"

namespace mato::qp::testing {

struct IpoptOutcome {
  // Solved: Solve_Succeeded or Solved_To_Acceptable_Level (return_code tells which).
  enum class Verdict { Solved, Infeasible, Other };
  Verdict verdict = Verdict::Other;
  int return_code = 0;  // Ipopt::ApplicationReturnStatus
  VecX x, y, z;         // y, z in the convention of result.hpp
  double objective = 0.0;
};

IpoptOutcome solve_with_ipopt(const Problem& problem, double tolerance = 1e-11);

}  // namespace mato::qp::testing
