// Bad data and bad settings give InvalidInput naming the first offending element.
#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "mato/core/error.hpp"
#include "qp_test_support.hpp"

namespace mato::qp::testing {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Problem valid_problem() {
  Problem p(3, 2);
  p.P = MatX::Identity(3, 3);
  p.P(0, 1) = p.P(1, 0) = 0.2;
  p.q << 1, -1, 0.5;
  p.C << 1, 2, 3, -1, 0, 1;
  p.l << -1, -kInf;
  p.u << 1, 2;
  p.x_min << -5, -5, -kInf;
  p.x_max << 5, kInf, 5;
  return p;
}

struct Case {
  const char* name;
  std::function<void(Problem&)> damage;
  InputIssue::Kind kind;
  const char* field;
  int row;
  int col;
};

class QpInvalidInput : public ::testing::TestWithParam<Case> {};

TEST_P(QpInvalidInput, IsReportedWithTheElement) {
  const Case& c = GetParam();
  Problem p = valid_problem();
  ASSERT_EQ(solve_fresh(p).status, Status::Solved);
  c.damage(p);
  Workspace ws(3, 2);
  Result r;
  EXPECT_EQ(solve(p, {}, ws, r), Status::InvalidInput);
  EXPECT_EQ(r.status, Status::InvalidInput);
  EXPECT_EQ(r.issue.kind, c.kind);
  EXPECT_STREQ(r.issue.field, c.field);
  EXPECT_EQ(r.issue.row, c.row);
  EXPECT_EQ(r.issue.col, c.col);
  EXPECT_NE(describe(r).find(c.field), std::string::npos) << describe(r);
}

using Kind = InputIssue::Kind;
INSTANTIATE_TEST_SUITE_P(
    Data, QpInvalidInput,
    ::testing::Values(
        Case{"NanInP", [](Problem& p) { p.P(2, 1) = p.P(1, 2) = kNan; }, Kind::NotFinite, "P", 2,
             1},
        Case{"InfInP", [](Problem& p) { p.P(0, 0) = kInf; }, Kind::NotFinite, "P", 0, 0},
        Case{"NanInQ", [](Problem& p) { p.q[1] = kNan; }, Kind::NotFinite, "q", 1, -1},
        Case{"InfInC", [](Problem& p) { p.C(1, 2) = -kInf; }, Kind::NotFinite, "C", 1, 2},
        Case{"NanInL", [](Problem& p) { p.l[0] = kNan; }, Kind::NotFinite, "l", 0, -1},
        Case{"NanInXMax", [](Problem& p) { p.x_max[2] = kNan; }, Kind::NotFinite, "x_max", 2, -1},
        Case{"LAboveU", [](Problem& p) { p.l[0] = 1.5; }, Kind::EmptyInterval, "l", 0, -1},
        Case{"LIsPlusInf",
             [](Problem& p) {
               p.l[1] = kInf;
               p.u[1] = kInf;
             },
             Kind::EmptyInterval, "l", 1, -1},
        Case{"UIsMinusInf", [](Problem& p) { p.u[1] = -kInf; }, Kind::EmptyInterval, "u", 1, -1},
        Case{"XMinAboveXMax", [](Problem& p) { p.x_min[0] = 6; }, Kind::EmptyInterval, "x_min", 0,
             -1},
        Case{"Asymmetric", [](Problem& p) { p.P(2, 0) = 0.1; }, Kind::NotSymmetric, "P", 2, 0},
        Case{"Indefinite", [](Problem& p) { p.P(2, 2) = -1.0; }, Kind::NotConvex, "P", 2, -1},
        Case{"IndefiniteOffDiagonal", [](Problem& p) { p.P(0, 1) = p.P(1, 0) = 2.0; },
             Kind::NotConvex, "P", 1, -1},
        Case{"WrongQSize",
             [](Problem& p) {
               p.q.resize(4);
               p.q.setZero();
             },
             Kind::Size, "q", -1, -1},
        Case{"WrongCSize",
             [](Problem& p) {
               p.C.resize(2, 2);
               p.C.setZero();
             },
             Kind::Size, "C", -1, -1},
        Case{"WrongBoundSize",
             [](Problem& p) {
               p.u.resize(3);
               p.u.setZero();
             },
             Kind::Size, "u", -1, -1}),
    [](const ::testing::TestParamInfo<Case>& case_info) {
      return std::string(case_info.param.name);
    });

TEST(QpInvalidInputSettings, OutOfRangeSettingsAreNamed) {
  const Problem p = valid_problem();
  const std::pair<std::function<void(Settings&)>, const char*> cases[] = {
      {[](Settings& s) { s.feasibility_tolerance = 0.0; }, "settings.feasibility_tolerance"},
      {[](Settings& s) { s.dependency_tolerance = 1.0; }, "settings.dependency_tolerance"},
      {[](Settings& s) { s.max_iterations = -1; }, "settings.max_iterations"},
      {[](Settings& s) { s.regularization = kNan; }, "settings.regularization"},
      {[](Settings& s) { s.max_proximal_iterations = 0; }, "settings.max_proximal_iterations"},
  };
  for (const auto& [damage, field] : cases) {
    Settings settings;
    damage(settings);
    const Result r = solve_fresh(p, settings);
    EXPECT_EQ(r.status, Status::InvalidInput) << field;
    EXPECT_EQ(r.issue.kind, InputIssue::Kind::BadSetting) << field;
    EXPECT_STREQ(r.issue.field, field);
  }
}

TEST(QpInvalidInputSettings, WorkspaceAndGuessSizesAreChecked) {
  const Problem p = valid_problem();
  Workspace small(2, 2);
  Result r;
  EXPECT_EQ(solve(p, {}, small, r), Status::InvalidInput);
  EXPECT_EQ(r.issue.kind, InputIssue::Kind::Size);
  EXPECT_STREQ(r.issue.field, "P");
  Workspace ws(3, 2);
  ActiveSet guess;
  guess.resize(3, 5);
  EXPECT_EQ(solve(p, {}, guess, ws, r), Status::InvalidInput);
  EXPECT_STREQ(r.issue.field, "guess");
  EXPECT_THROW(Workspace(-1, 2), mato::Error);
}

TEST(QpInvalidInputSettings, DescribeNamesTheProblem) {
  Problem p = valid_problem();
  p.C(1, 2) = kNan;
  EXPECT_EQ(describe(solve_fresh(p)), "invalid input: C(1, 2) is not finite");
  EXPECT_EQ(std::string(to_string(Status::PrimalInfeasible)), "primal infeasible");
}

}  // namespace
}  // namespace mato::qp::testing
