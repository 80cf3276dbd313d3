// Infeasible or contradictory specs end in bounded time with a reason naming the likely cause;
// malformed inputs are one clear mato::Error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_support.hpp"

namespace mato::centroidal {
namespace {

CentroidalOptions bounded() {
  CentroidalOptions options = test::test_options();
  options.solver.max_iterations = 150;
  options.solver.max_cpu_time = 30.0;
  options.solver.max_wall_time = 60.0;
  return options;
}

TEST(BadInput, JumpLongerThanTheLegsAllowEndsWithAReason) {
  // The twisting jump asked to land 2.5 m away after 0.4 s of flight.
  motion::MotionSpec s = test::spec("twisting_jump");
  s.final.position = Vec3(2.5, 0.0, 0.29);
  const CentroidalResult result = solve(test::problem(s), bounded());
  std::printf("long jump: %s after %d iterations (%.2f s CPU): %s\n",
              to_string(result.stats.status), result.stats.iterations, result.stats.cpu_time,
              result.stats.reason.c_str());
  EXPECT_FALSE(result.success());
  EXPECT_LE(result.stats.iterations, 150);
  EXPECT_NE(result.stats.reason.find("likely cause"), std::string::npos);
  EXPECT_TRUE(result.stats.reason.find("legs") != std::string::npos ||
              result.stats.reason.find("contact forces") != std::string::npos)
      << result.stats.reason;
}

TEST(BadInput, ContradictoryPosesAreReportedWithoutSolving) {
  // Standing 0.6 m high with the feet on the ground: no leg reaches.
  motion::MotionSpec s = test::spec("twisting_jump");
  s.initial.position = Vec3(0.0, 0.0, 0.6);
  const CentroidalResult result = solve(test::problem(s), bounded());
  EXPECT_EQ(result.stats.status, SolveStatus::Infeasible);
  EXPECT_EQ(result.stats.iterations, 0);
  EXPECT_EQ(result.stats.ipopt_message, "not run");
  EXPECT_NE(result.stats.reason.find("contradicts itself"), std::string::npos)
      << result.stats.reason;
  EXPECT_NE(result.stats.reason.find("kinematic range (3l), FR, z, knot 0"), std::string::npos)
      << result.stats.reason;
}

TEST(BadInput, FinalFootholdsFarFromTheFinalPose) {
  motion::MotionSpec s = test::spec("trot");
  motion::LegVectors feet;
  feet << 1.19, 1.19, 0.81, 0.81, -0.115, 0.115, -0.115, 0.115, 0.0, 0.0, 0.0, 0.0;
  s.final.feet = feet;  // 0.8 m ahead of where the final pose puts the hips
  const CentroidalResult result = solve(test::problem(s), bounded());
  EXPECT_EQ(result.stats.status, SolveStatus::Infeasible);
  EXPECT_NE(result.stats.reason.find("kinematic range (3l)"), std::string::npos)
      << result.stats.reason;
  EXPECT_NE(result.stats.reason.find("knot 120"), std::string::npos) << result.stats.reason;
}

TEST(BadInput, StanceFootFixedOverAGap) {
  motion::MotionSpec s = test::spec("twisting_jump");
  s.terrain.gaps.push_back({{0.1, 0.3, -0.3, 0.0}});  // under FR's initial foothold
  const CentroidalResult result = solve(test::problem(s), bounded());
  EXPECT_EQ(result.stats.status, SolveStatus::Infeasible);
  EXPECT_NE(result.stats.reason.find("no support"), std::string::npos) << result.stats.reason;
}

TEST(BadInput, GuessedFootholdsAvoidAGap) {
  // A gap where the trot's last footholds would nominally go: the guess steps beside it and
  // the solve succeeds with every stance foot supported.
  motion::MotionSpec s = test::spec("trot");
  s.terrain.gaps.push_back({{0.55, 0.65, -1.0, 1.0}});
  const CentroidalProblem p = test::problem(s);
  const CentroidalResult result = solve(p, bounded());
  EXPECT_EQ(result.stats.status, SolveStatus::Success) << result.stats.reason;
  test::expect_physical(result.trajectory, p);
}

TEST(BadInput, MalformedReferenceOrWarmStartIsAnError) {
  const CentroidalProblem p = test::coarse_problem("twisting_jump", 0.1);
  WholeBodyReference short_reference;
  short_reference.knots.resize(3);
  SolveInputs inputs;
  inputs.reference = &short_reference;
  EXPECT_NE(test::message_of([&] {
              solve(p, bounded(), inputs);
            }).find("has 3 knots, the centroidal problem 11"),
            std::string::npos);
  WholeBodyReference bad_inertia;
  bad_inertia.knots.resize(11);
  bad_inertia.knots[4].inertia(2, 2) = -1.0;
  inputs.reference = &bad_inertia;
  EXPECT_NE(test::message_of([&] {
              solve(p, bounded(), inputs);
            }).find("knot 4: inertia is not positive definite"),
            std::string::npos);
  WholeBodyReference flat_inertia;  // positive definite, but I1 + I2 < I3: no rigid body
  flat_inertia.knots.resize(11);
  flat_inertia.knots[7].inertia = Vec3(0.01, 0.02, 0.05).asDiagonal();
  inputs.reference = &flat_inertia;
  EXPECT_NE(test::message_of([&] { solve(p, bounded(), inputs); })
                .find("knot 7: inertia has principal moments 0.01, "
                      "0.02, 0.05, which break the triangle"),
            std::string::npos);
  CentroidalResult other;
  other.trajectory.knots.resize(5);
  SolveInputs warm;
  warm.warm_start = &other;
  EXPECT_NE(test::message_of([&] { solve(p, bounded(), warm); }).find("initial guess has 5 knots"),
            std::string::npos);
}

TEST(BadInput, IpoptOptionsFileIsReadOnlyWhenNamedAndMustExist) {
  const CentroidalProblem p = test::problem(test::spec("twisting_jump"));
  CentroidalOptions options = bounded();
  options.solver.options_file = ::testing::TempDir() + "/mato_no_such_ipopt.opt";
  EXPECT_THROW(solve(p, options), Error);
  // A named file is read: one that caps Ipopt at 2 iterations stops the solve there.
  options.solver.options_file = ::testing::TempDir() + "/mato_two_iterations.opt";
  { std::ofstream(options.solver.options_file) << "max_iter 2\n"; }
  const CentroidalResult capped = solve(p, options);
  EXPECT_EQ(capped.stats.status, SolveStatus::IterationLimit) << capped.stats.reason;
  EXPECT_EQ(capped.stats.iterations, 2);
  // An ipopt.opt in the working directory is not read unless named.
  const std::filesystem::path cwd = std::filesystem::current_path();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "mato_cwd_ipopt";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(options.solver.options_file, dir / "ipopt.opt",
                             std::filesystem::copy_options::overwrite_existing);
  options.solver.options_file.clear();
  struct RestoreDirectory {
    std::filesystem::path path;
    ~RestoreDirectory() { std::filesystem::current_path(path); }
  } restore{cwd};
  std::filesystem::current_path(dir);
  const CentroidalResult unaffected = solve(p, options);
  EXPECT_TRUE(unaffected.success()) << unaffected.stats.reason;
  EXPECT_GT(unaffected.stats.iterations, 2);
}

}  // namespace
}  // namespace mato::centroidal
