// Exact derivatives of the NLP (gradient, constraint Jacobian, Lagrangian Hessian) against
// central finite differences, for every inertia model, on coarse versions of the shipped motions;
// and Ipopt's own second-order derivative checker as a second opinion.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mato::centroidal {
namespace {

struct Errors {
  double gradient = 0.0, jacobian = 0.0, jacobian_structure = 0.0, hessian = 0.0,
         hessian_structure = 0.0;
};

// A generic point near the spec guess: every variable moved by up to 5 % of its scale.
VecX perturbed_guess(const CentroidalNlp& nlp, const CentroidalTrajectory& guess, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  VecX x = nlp.pack(guess);
  for (int i = 0; i < x.size(); ++i)
    if (nlp.variable_lower()[i] != nlp.variable_upper()[i])
      x[i] += u(rng) * nlp.variable_scale()[i];
  return x;
}

MatX dense_jacobian(const CentroidalNlp& nlp, const VecX& x) {
  VecX values(static_cast<Eigen::Index>(nlp.jacobian_rows().size()));
  nlp.jacobian_values(x.data(), values.data());
  MatX J = MatX::Zero(nlp.num_constraints(), nlp.num_variables());
  for (Eigen::Index k = 0; k < values.size(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    EXPECT_EQ(J(nlp.jacobian_rows()[i], nlp.jacobian_cols()[i]), 0.0) << "duplicate Jacobian entry";
    J(nlp.jacobian_rows()[i], nlp.jacobian_cols()[i]) = values[k];
  }
  return J;
}

// Gradient of the Lagrangian f + lambda^T g, assembled from the analytic pieces.
VecX lagrangian_gradient(const CentroidalNlp& nlp, const VecX& x, const VecX& lambda) {
  VecX grad(nlp.num_variables());
  nlp.objective_gradient(x.data(), grad.data());
  VecX values(static_cast<Eigen::Index>(nlp.jacobian_rows().size()));
  nlp.jacobian_values(x.data(), values.data());
  for (std::size_t k = 0; k < nlp.jacobian_rows().size(); ++k)
    grad[nlp.jacobian_cols()[k]] +=
        values[static_cast<Eigen::Index>(k)] * lambda[nlp.jacobian_rows()[k]];
  return grad;
}

Errors check(const CentroidalNlp& nlp, const VecX& x, unsigned seed) {
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  VecX lambda(m);
  for (int i = 0; i < m; ++i) lambda[i] = normal(rng);

  Errors e;
  VecX grad(n);
  nlp.objective_gradient(x.data(), grad.data());
  const MatX J = dense_jacobian(nlp, x);
  // Hessian: symmetric dense from the lower triangle; no duplicates, only the lower triangle.
  VecX hv(static_cast<Eigen::Index>(nlp.hessian_rows().size()));
  nlp.hessian_values(x.data(), 1.0, lambda.data(), hv.data());
  MatX H = MatX::Zero(n, n);
  MatX in_structure = MatX::Zero(n, n);
  for (Eigen::Index k = 0; k < hv.size(); ++k) {
    const int r = nlp.hessian_rows()[static_cast<std::size_t>(k)],
              c = nlp.hessian_cols()[static_cast<std::size_t>(k)];
    EXPECT_GE(r, c) << "Hessian entry above the diagonal";
    EXPECT_EQ(in_structure(r, c), 0.0) << "duplicate Hessian entry";
    in_structure(r, c) = in_structure(c, r) = 1.0;
    H(r, c) = H(c, r) = hv[k];
  }
  MatX J_structure = MatX::Zero(m, n);
  for (std::size_t k = 0; k < nlp.jacobian_rows().size(); ++k)
    J_structure(nlp.jacobian_rows()[k], nlp.jacobian_cols()[k]) = 1.0;

  VecX g_plus(m), g_minus(m);
  for (int i = 0; i < n; ++i) {
    const double h = 1e-5 * nlp.variable_scale()[i];
    VecX xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    const double df = (nlp.objective(xp.data()) - nlp.objective(xm.data())) / (2 * h);
    e.gradient = std::max(e.gradient, std::abs(df - grad[i]) / (1.0 + std::abs(grad[i])));
    EXPECT_TRUE(nlp.constraints(xp.data(), g_plus.data()));
    EXPECT_TRUE(nlp.constraints(xm.data(), g_minus.data()));
    const VecX dg = (g_plus - g_minus) / (2 * h);
    for (int r = 0; r < m; ++r) {
      const double error = std::abs(dg[r] - J(r, i)) / (1.0 + std::abs(J(r, i)));
      if (J_structure(r, i) != 0.0) e.jacobian = std::max(e.jacobian, error);
      else e.jacobian_structure = std::max(e.jacobian_structure, std::abs(dg[r]));
    }
    const VecX dl =
        (lagrangian_gradient(nlp, xp, lambda) - lagrangian_gradient(nlp, xm, lambda)) / (2 * h);
    for (int r = 0; r < n; ++r) {
      const double error = std::abs(dl[r] - H(r, i)) / (1.0 + std::abs(H(r, i)));
      if (in_structure(r, i) != 0.0) e.hessian = std::max(e.hessian, error);
      else e.hessian_structure = std::max(e.hessian_structure, std::abs(dl[r]));
    }
  }
  return e;
}

void expect_exact(const Errors& e, const std::string& what) {
  ::testing::Test::RecordProperty(what + "_gradient", std::to_string(e.gradient));
  ::testing::Test::RecordProperty(what + "_jacobian", std::to_string(e.jacobian));
  ::testing::Test::RecordProperty(what + "_hessian", std::to_string(e.hessian));
  std::printf(
      "%-28s max rel. error: gradient %.1e, Jacobian %.1e (outside structure %.1e), Hessian %.1e "
      "(outside structure %.1e)\n",
      what.c_str(), e.gradient, e.jacobian, e.jacobian_structure, e.hessian, e.hessian_structure);
  // Central differences with steps of 1e-5 of each variable's scale: the errors left are
  // rounding (they shrink as the step grows), largest where the inertia tracking is large.
  EXPECT_LT(e.gradient, 1e-6) << what;
  EXPECT_LT(e.jacobian, 1e-7) << what;
  EXPECT_LT(e.jacobian_structure, 1e-7) << what;
  EXPECT_LT(e.hessian, 1e-6) << what;
  EXPECT_LT(e.hessian_structure, 1e-7) << what;
}

// A whole-body-like reference: the guess perturbed, inertia the standing one turned with it.
WholeBodyReference synthetic_reference(const CentroidalProblem& p,
                                       const CentroidalTrajectory& guess) {
  WholeBodyReference ref;
  for (const CentroidalKnot& k : guess.knots) {
    ReferenceKnot r;
    r.com = k.com + Vec3(0.01, -0.02, 0.015);
    r.linear_momentum = p.robot.mass * k.com_velocity + Vec3(0.1, 0.0, -0.2);
    r.angular_momentum = k.angular_momentum + Vec3(0.05, 0.02, -0.1);
    r.feet = k.feet.array() + 0.01;
    const Mat3 R = rotation_from_rpy(Vec3(k.theta + Vec3(0.05, -0.03, 0.2)));
    r.inertia = R * p.robot.standing_inertia * R.transpose();
    ref.knots.push_back(r);
  }
  return ref;
}

TEST(Derivatives, RigidInertiaOnFlatGround) {
  const CentroidalProblem p = test::coarse_problem("twisting_jump", 0.05);
  const CentroidalNlp nlp(p, test::test_options());
  ASSERT_EQ(nlp.inertia_model(), InertiaModel::Rigid);
  EXPECT_EQ(nlp.variables_per_knot(), 42);
  expect_exact(check(nlp, perturbed_guess(nlp, guess_from_spec(p, false), 1), 2),
               "rigid, twisting jump");
}

TEST(Derivatives, RigidInertiaOnRampsWithWaypoints) {
  const CentroidalProblem p = test::coarse_problem("parkour", 0.05);
  const CentroidalNlp nlp(p, test::test_options());
  expect_exact(check(nlp, perturbed_guess(nlp, guess_from_spec(p, false), 3), 4), "rigid, parkour");
}

TEST(Derivatives, ReferenceInertiaWithTracking) {
  const CentroidalProblem p = test::coarse_problem("canter", 0.02);
  const CentroidalTrajectory guess = guess_from_spec(p, false);
  const WholeBodyReference ref = synthetic_reference(p, guess);
  const CentroidalNlp nlp(p, test::test_options(), &ref);
  ASSERT_EQ(nlp.inertia_model(), InertiaModel::Reference);
  ASSERT_TRUE(nlp.has_tracking());
  expect_exact(check(nlp, perturbed_guess(nlp, guess, 5), 6), "reference CRB, canter");
}

TEST(Derivatives, EllipsoidWithAndWithoutReference) {
  const CentroidalProblem p = test::coarse_problem("zero_g_reorientation", 0.05);
  const CentroidalTrajectory guess = guess_from_spec(p, true);
  const CentroidalNlp first(p, test::test_options());
  ASSERT_EQ(first.inertia_model(), InertiaModel::Ellipsoid);
  EXPECT_EQ(first.variables_per_knot(), 48);
  expect_exact(check(first, perturbed_guess(first, guess, 7), 8), "ellipsoid, zero-g");
  const WholeBodyReference ref = synthetic_reference(p, guess);
  const CentroidalNlp tracking(p, test::test_options(), &ref);
  expect_exact(check(tracking, perturbed_guess(tracking, guess, 9), 10),
               "ellipsoid + reference, zero-g");
}

TEST(Derivatives, EllipsoidWithContacts) {
  const CentroidalProblem p = test::coarse_problem("twisting_jump", 0.05);
  CentroidalOptions options = test::test_options();
  options.ellipsoid = true;
  const CentroidalTrajectory guess = guess_from_spec(p, true);
  const WholeBodyReference ref = synthetic_reference(p, guess);
  const CentroidalNlp nlp(p, options, &ref);
  expect_exact(check(nlp, perturbed_guess(nlp, guess, 11), 12), "ellipsoid + reference, jump");
}

TEST(Derivatives, TargetsWithFreeOrientation) {
  // A final base position and a turning angular velocity without a final orientation: these
  // targets become nonlinear rows.
  motion::MotionSpec s = test::spec("twisting_jump");
  s.options.time_step = 0.05;
  s.contacts = motion::ContactSchedule(s.contacts.stance(), s.duration, 0.05);
  s.final.rpy.reset();
  s.final.angular_velocity = Vec3(0.1, -0.2, 0.5);
  const CentroidalProblem p = test::problem(s);
  const CentroidalNlp nlp(p, test::test_options());
  int position = 0, angular = 0;
  for (int row = 0; row < nlp.num_constraints(); ++row) {
    position += nlp.constraint_info(row).kind == ConstraintKind::PositionTarget;
    angular += nlp.constraint_info(row).kind == ConstraintKind::AngularVelocityTarget;
  }
  EXPECT_EQ(position, 3);
  EXPECT_EQ(angular, 3);
  expect_exact(check(nlp, perturbed_guess(nlp, guess_from_spec(p, false), 13), 14),
               "free final orientation");
}

// Ipopt's log of a derivative check (max_iter 0) of the problem.
std::string ipopt_derivative_check(const CentroidalProblem& p,
                                   SolverSettings::DerivativeTest test) {
  CentroidalOptions options = test::test_options();
  options.solver.derivative_test = test;
  options.solver.max_iterations = 0;
  const std::string log = (std::filesystem::temp_directory_path() /
                           ("mato_centroidal_dercheck_" + std::to_string(::getpid()) + ".log"))
                              .string();
  options.solver.output_file = log;
  solve(p, options);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(log);
  return text.str();
}

TEST(Derivatives, IpoptFirstOrderCheckerFindsNoError) {
  const std::string log = ipopt_derivative_check(test::coarse_problem("twisting_jump", 0.1),
                                                 SolverSettings::DerivativeTest::FirstOrder);
  EXPECT_NE(log.find("Starting derivative checker for first derivatives"), std::string::npos);
  EXPECT_NE(log.find("No errors detected by derivative checker"), std::string::npos) << log;
}

TEST(Derivatives, IpoptSecondOrderCheckerFindsNoError) {
  // Ipopt 3.11's second-order checker is slow beyond a few hundred variables: a 0.2 s stand
  // (five knots, all feet in stance, a small turn and lift) and the ellipsoid on four knots.
  motion::MotionSpec s = test::spec("twisting_jump");
  s.duration = 0.2;
  s.options.time_step = 0.05;
  std::array<std::vector<motion::Interval>, kNumLegs> stance;
  for (auto& leg : stance) leg = {{0.0, 0.2}};
  s.contacts = motion::ContactSchedule(stance, 0.2, 0.05);
  s.final = motion::Pose{};
  s.final.position = Vec3(0.02, 0.0, 0.31);
  s.final.rpy = Vec3(0.0, 0.05, 0.2);
  const std::string contacts =
      ipopt_derivative_check(test::problem(s), SolverSettings::DerivativeTest::SecondOrder);
  EXPECT_NE(contacts.find("Starting derivative checker for second derivatives"), std::string::npos);
  EXPECT_NE(contacts.find("No errors detected by derivative checker"), std::string::npos)
      << contacts;
  const std::string ellipsoid =
      ipopt_derivative_check(test::coarse_problem("zero_g_reorientation", 0.5),
                             SolverSettings::DerivativeTest::SecondOrder);
  EXPECT_NE(ellipsoid.find("No errors detected by derivative checker"), std::string::npos)
      << ellipsoid;
}

}  // namespace
}  // namespace mato::centroidal
