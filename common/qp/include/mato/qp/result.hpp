#pragma once
// What a solve returns: status, primal solution, multipliers, active set, diagnostics.
#include <cstdint>
#include <string>
#include <vector>

#include "mato/core/types.hpp"

namespace mato::qp {

enum class Status : std::uint8_t {
  Solved,            // x optimal within the tolerances; y, z its multipliers
  PrimalInfeasible,  // no x satisfies the constraints; y, z hold a Farkas certificate
  DualInfeasible,    // objective unbounded below (only possible for semidefinite P); x is a ray
  IterationLimit,    // Settings::max_iterations reached; x, y, z are the last dual-feasible iterate
  InvalidInput,      // data rejected before solving; Result::issue says which element
};

// Where a row or a variable bound stands at the solution.
enum class Side : std::int8_t {
  Inactive,  // strictly between its bounds (or not in the active set)
  Lower,     // in the active set at its lower bound
  Upper,     // in the active set at its upper bound
  Equality,  // an equality (both bounds equal): always enforced
};

// One Side per row and per variable; the warm start of the next solve.
struct ActiveSet {
  std::vector<Side> rows;  // m
  std::vector<Side> vars;  // n
  void resize(int num_variables, int num_constraints);
  void clear();       // everything Inactive
  int count() const;  // entries that are not Inactive
};

// The first element that made the input invalid.
struct InputIssue {
  enum class Kind : std::uint8_t {
    None,
    Size,           // a dimension disagrees with the workspace or the rest of the problem
    NotFinite,      // NaN or infinity where a finite number is required
    EmptyInterval,  // lower bound above upper bound, l = +inf or u = -inf
    NotSymmetric,   // P(row, col) != P(col, row)
    NotConvex,      // P is not positive semidefinite (Cholesky pivot at row)
    BadSetting,     // a Settings field out of range (field names it)
  };
  Kind kind = Kind::None;
  const char* field = "";  // "P", "q", "C", "l", "u", "x_min", "x_max", "settings.<name>"
  int row = -1;
  int col = -1;
};

struct Result {
  Status status = Status::InvalidInput;
  // Multiplier convention: stationarity reads P x + q + C' y + z = 0, with y_i > 0 only when
  // row i is at its upper bound and y_i < 0 only at its lower bound (same for z and x).
  VecX x;                  // n
  VecX y;                  // m
  VecX z;                  // n
  double objective = 0.0;  // 1/2 x'Px + q'x when solved; NaN otherwise (-inf if unbounded)
  ActiveSet active;
  // Active-set changes (additions + removals) made by the dual iteration. Taking in a
  // warm-start guess is counted separately, and dropping its wrong-signed members not at all.
  int iterations = 0;
  int warm_start_accepted = 0;  // guessed constraints taken into the initial active set
  int proximal_iterations = 0;  // > 1 only for semidefinite P
  double regularization = 0.0;  // delta added to diag(P) (0 when P was definite)
  InputIssue issue;             // set when status == InvalidInput

  Result() = default;
  Result(int num_variables, int num_constraints);
  void resize(int num_variables, int num_constraints);
};

const char* to_string(Status status);
// One line for logs and error messages, e.g. "solved in 14 iterations" or
// "invalid input: C(3, 7) is not finite".
std::string describe(const Result& result);

}  // namespace mato::qp
