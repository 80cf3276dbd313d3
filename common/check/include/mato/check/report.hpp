#pragma once
// Contract: what the checker returns. One CheckResult per check kind: the worst sample (value,
// the bound at that sample, where), how many samples were judged and how many broke the bound.
// A kind with no samples (e.g. impulses of a motion without touchdowns) is "n/a" and passes.
// The report's verdict is the AND of all results. No I/O here except text formatting.
#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace mato::check {

enum class CheckKind {
  Schedule,         // trajectory's contact flags and times vs the spec's schedule (knots)
  Integration,      // q_{k+1} (-) q_k = dt v_{k+1} (m/s, rad/s)
  DynamicsBase,     // base rows of M a + b - [0; tau] - J^T f (N, N m)
  DynamicsJoints,   // joint rows of the same (N m)
  Momentum,         // contact-free motions: dh/dt = [m g + sum f; sum (p - c) x f] (N, N m)
  ImpulseResidual,  // touchdowns: M (v+ - v-) - J^T Lambda after least squares (N s)
  StanceSpeed,      // stance foot-sphere centre speed (m/s)
  StanceDistance,   // |stance sphere distance to the surface| (m)
  StanceDrift,      // stance foot distance from its first knot's position (m)
  LandingDistance,  // |sphere distance| at the first stance knot after a swing (m)
  SwingClearance,   // swing sphere distance to the surface, >= 0 (m)
  FrictionCone,     // |f_t| - mu f_n (N)
  NormalForce,      // f_n (N), >= bound
  ImpulseCone,      // |Lambda_t| - mu Lambda_n (N s)
  ImpulseNormal,    // Lambda_n (N s), >= bound
  LiftoffForce,     // |f| of a swing foot (N)
  ForceStep,        // per-axis change of a stance force between knots (N), spec's force_rate
  JointPosition,    // distance outside [lower, upper] (rad)
  JointVelocity,    // |qdot| (rad/s) vs the velocity limit
  JointEffort,      // |tau| (N m) vs effort
  TorqueSpeed,      // |tau| (N m) vs min(effort, stall (1 - |w| / no_load))
};
inline constexpr int kNumCheckKinds = static_cast<int>(CheckKind::TorqueSpeed) + 1;

// snake_case name used in tables and JSON, e.g. "stance_distance".
const char* check_name(CheckKind kind);

enum class Sense { AtMost, AtLeast };  // value <= bound, or value >= bound

struct CheckResult {
  CheckKind kind = CheckKind::Schedule;
  Sense sense = Sense::AtMost;
  std::string unit;    // of worst and bound
  double worst = 0.0;  // value at the worst sample
  double bound = 0.0;  // bound at the worst sample
  int knot = -1;       // -1: no sample
  double time = 0.0;   // s, of that knot
  std::string where;   // leg, joint or row of the worst sample ("" if none)
  int samples = 0;     // values judged
  int violations = 0;  // values past their bound
  std::string note;    // e.g. why the kind does not apply

  bool applies() const { return samples > 0; }
  bool passed() const { return violations == 0; }
  // Judges one value. `scale` makes samples with different bounds comparable (the worst is the
  // largest (value - bound) / scale past, or nearest to, the bound); NaN counts as a violation.
  void consider(double value, double sample_bound, int at_knot, double at_time,
                std::string_view at_where, double scale = 1.0);

  double score = -std::numeric_limits<double>::infinity();  // of the worst sample
};

CheckResult make_result(CheckKind kind, Sense sense, std::string unit);

struct CheckReport {
  std::string robot;
  std::string motion;
  int knots = 0;
  std::vector<CheckResult> results;  // in CheckKind order, one each

  bool passed() const;
  const CheckResult& operator[](CheckKind kind) const;
  int failed_count() const;
};

// Fixed-width table: check, worst, bound, where, verdict; then "verdict: PASS|FAIL (n of m
// checks fail)".
std::string format_table(const CheckReport& report);
// "PASS" / "FAIL" / "n/a".
const char* verdict_word(const CheckResult& result);

}  // namespace mato::check
