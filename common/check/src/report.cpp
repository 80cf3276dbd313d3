#include "mato/check/report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "mato/core/error.hpp"

namespace mato::check {

const char* check_name(CheckKind kind) {
  static constexpr std::array<const char*, kNumCheckKinds> kNames = {
      "schedule",         "integration",   "dynamics_base",   "dynamics_joints", "momentum",
      "impulse_residual", "stance_speed",  "stance_distance", "stance_drift",    "landing_distance",
      "swing_clearance",  "friction_cone", "normal_force",    "impulse_cone",    "impulse_normal",
      "liftoff_force",    "force_step",    "joint_position",  "joint_velocity",  "joint_effort",
      "torque_speed"};
  return kNames.at(static_cast<std::size_t>(kind));
}

void CheckResult::consider(double value, double sample_bound, int at_knot, double at_time,
                           std::string_view at_where, double scale) {
  const double past = sense == Sense::AtMost ? value - sample_bound : sample_bound - value;
  const double s = std::isnan(past) ? std::numeric_limits<double>::infinity() : past / scale;
  ++samples;
  if (!(past <= 0.0)) ++violations;
  if (samples == 1 || s > score) {
    score = s;
    worst = value;
    bound = sample_bound;
    knot = at_knot;
    time = at_time;
    where.assign(at_where);
  }
}

CheckResult make_result(CheckKind kind, Sense sense, std::string unit) {
  CheckResult r;
  r.kind = kind;
  r.sense = sense;
  r.unit = std::move(unit);
  return r;
}

bool CheckReport::passed() const {
  for (const CheckResult& r : results) {
    if (!r.passed()) return false;
  }
  return true;
}

int CheckReport::failed_count() const {
  int n = 0;
  for (const CheckResult& r : results) n += r.passed() ? 0 : 1;
  return n;
}

const CheckResult& CheckReport::operator[](CheckKind kind) const {
  for (const CheckResult& r : results) {
    if (r.kind == kind) return r;
  }
  fail("check report of '{}' has no result '{}'", motion, check_name(kind));
}

const char* verdict_word(const CheckResult& result) {
  if (!result.applies()) return "n/a";
  return result.passed() ? "PASS" : "FAIL";
}

std::string format_table(const CheckReport& report) {
  std::string out =
      fmt::format("check of '{}' on {} ({} knots)\n", report.motion, report.robot, report.knots);
  out += fmt::format("{:<17} {:>13} {:>15} {:<12} {:<38} {}\n", "check", "worst", "bound", "unit",
                     "where", "verdict");
  for (const CheckResult& r : report.results) {
    if (!r.applies()) {
      out += fmt::format("{:<17} {:>13} {:>15} {:<12} {:<38} {}\n", check_name(r.kind), "-", "-",
                         r.unit, r.note.empty() ? "no samples" : r.note, "n/a");
      continue;
    }
    const std::string where = fmt::format("knot {} (t {:.3f} s) {}", r.knot, r.time, r.where);
    const std::string bound =
        fmt::format("{} {:.4g}", r.sense == Sense::AtMost ? "<=" : ">=", r.bound);
    const std::string verdict =
        r.passed() ? "PASS" : fmt::format("FAIL ({} of {})", r.violations, r.samples);
    out += fmt::format("{:<17} {:>13.6g} {:>15} {:<12} {:<38} {}\n", check_name(r.kind), r.worst,
                       bound, r.unit, where, verdict);
  }
  out += fmt::format("verdict: {} ({} of {} checks fail)\n", report.passed() ? "PASS" : "FAIL",
                     report.failed_count(), report.results.size());
  return out;
}

}  // namespace mato::check
