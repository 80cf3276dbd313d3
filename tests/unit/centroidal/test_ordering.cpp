// MUMPS's SCOTCH ordering as solve() runs it (mato/centroidal/ordering.hpp): the same solve
// gives the same solution to the last bit whatever this process solved before; it is the
// solution AMF's factorisations reach, to the solver's tolerances; without SCOTCH on one thread
// solve() falls back to AMF and says so.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "mato/centroidal/ordering.hpp"
#include "test_support.hpp"

namespace mato::centroidal {
namespace {

CentroidalOptions with_ordering(SolverSettings::Ordering ordering) {
  CentroidalOptions o = test::test_options();
  o.solver.ordering = ordering;
  return o;
}

// Restores SCOTCH_PTHREAD_NUMBER when a test that changed it ends. The test binary runs its
// tests on one thread, so setenv here races with nothing.
class ScotchThreads {
 public:
  ScotchThreads() {
    const char* value = std::getenv("SCOTCH_PTHREAD_NUMBER");
    had_ = value != nullptr;
    if (had_) value_ = value;
  }
  ~ScotchThreads() {
    if (had_) ::setenv("SCOTCH_PTHREAD_NUMBER", value_.c_str(), 1);
    else ::unsetenv("SCOTCH_PTHREAD_NUMBER");
  }

 private:
  bool had_ = false;
  std::string value_;
};

TEST(Ordering, ScotchOnOneThreadIsTheDefault) {
  ASSERT_TRUE(scotch_runs_on_one_thread()) << "ctest sets SCOTCH_PTHREAD_NUMBER=1";
  const CentroidalResult r = solve(test::problem("twisting_jump"), test::test_options());
  ASSERT_TRUE(r.success()) << r.stats.reason;
  EXPECT_EQ(r.stats.ordering, "scotch");
}

// Without the reset, the second twisting-jump solve ordered from the generator state the
// zero-g solve left, and its solution differed in the last digits (about 4000 of the 6700
// figures of consensus_table_one's four Table I motions changed with the order of the motions).
TEST(Ordering, ScotchSolveIsTheSameAfterAnyOtherSolve) {
  const CentroidalProblem jump = test::problem("twisting_jump");
  const CentroidalOptions o = with_ordering(SolverSettings::Ordering::Scotch);
  const CentroidalResult first = solve(jump, o);
  ASSERT_TRUE(first.success()) << first.stats.reason;
  const CentroidalResult other = solve(test::problem("zero_g_reorientation"), o);
  ASSERT_TRUE(other.success()) << other.stats.reason;
  const CentroidalResult again = solve(jump, o);
  ASSERT_TRUE(again.success()) << again.stats.reason;
  EXPECT_EQ(first.stats.iterations, again.stats.iterations);
  EXPECT_EQ(first.stats.objective, again.stats.objective);
  EXPECT_TRUE(first.warm_start.x == again.warm_start.x) << "the solutions differ";
}

// The ordering changes only the round-off of the KKT solves: SCOTCH's solution is AMF's, to the
// tolerances Ipopt stops at (tol 1e-6 on the scaled KKT error, constr_viol_tol 1e-8).
TEST(Ordering, ScotchReachesTheSolutionAmfReaches) {
  const CentroidalProblem jump = test::problem("twisting_jump");
  const CentroidalResult scotch = solve(jump, with_ordering(SolverSettings::Ordering::Scotch));
  const CentroidalResult amf = solve(jump, with_ordering(SolverSettings::Ordering::Amf));
  ASSERT_TRUE(scotch.success()) << scotch.stats.reason;
  ASSERT_TRUE(amf.success()) << amf.stats.reason;
  EXPECT_EQ(amf.stats.ordering, "amf");
  EXPECT_NEAR(scotch.stats.objective, amf.stats.objective, 1e-6 * std::abs(amf.stats.objective));
  double com = 0.0, force = 0.0;
  for (std::size_t k = 0; k < amf.trajectory.knots.size(); ++k) {
    const CentroidalKnot& a = amf.trajectory.knots[k];
    const CentroidalKnot& b = scotch.trajectory.knots[k];
    com = std::max(com, (a.com - b.com).norm());
    force = std::max(force, (a.forces - b.forces).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(com, 1e-5) << "m";
  EXPECT_LT(force, 1e-2) << "N";
}

TEST(Ordering, ScotchOnSeveralThreadsFallsBackToAmf) {
  const ScotchThreads restore;
  ::unsetenv("SCOTCH_PTHREAD_NUMBER");
  EXPECT_FALSE(scotch_runs_on_one_thread());
  const CentroidalResult r =
      solve(test::problem("twisting_jump"), with_ordering(SolverSettings::Ordering::Scotch));
  ASSERT_TRUE(r.success()) << r.stats.reason;
  EXPECT_EQ(r.stats.ordering, "amf");
  ::setenv("SCOTCH_PTHREAD_NUMBER", "4", 1);
  EXPECT_FALSE(scotch_runs_on_one_thread());
  run_scotch_on_one_thread();
  EXPECT_TRUE(scotch_runs_on_one_thread());
}

}  // namespace
}  // namespace mato::centroidal
