#include "check_report_json.hpp"

#include <cmath>
#include <fstream>

#include "mato/core/error.hpp"

namespace mato::cli {

namespace {

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json check_report_json(const check::CheckReport& report) {
  nlohmann::json checks = nlohmann::json::object();
  for (const check::CheckResult& r : report.results) {
    nlohmann::json c;
    c["verdict"] = !r.applies() ? "n/a" : r.passed() ? "pass" : "fail";
    c["worst"] = r.applies() ? number_or_null(r.worst) : nlohmann::json(nullptr);
    c["bound"] = r.applies() ? number_or_null(r.bound) : nlohmann::json(nullptr);
    c["sense"] = r.sense == check::Sense::AtMost ? "<=" : ">=";
    c["unit"] = r.unit;
    c["knot"] = r.knot;
    c["time"] = r.time;
    c["where"] = r.where;
    c["samples"] = r.samples;
    c["violations"] = r.violations;
    c["note"] = r.note;
    checks[check::check_name(r.kind)] = std::move(c);
  }
  return {{"verdict", report.passed() ? "pass" : "fail"},
          {"robot", report.robot},
          {"motion", report.motion},
          {"knots", report.knots},
          {"failed", report.failed_count()},
          {"checks", std::move(checks)}};
}

void save_trajectory_with_check(const std::string& trajectory_json,
                                const check::CheckReport& report, const std::string& path) {
  nlohmann::json root = nlohmann::json::parse(trajectory_json);
  root["check"] = check_report_json(report);
  std::ofstream out(path);
  ensure(static_cast<bool>(out), "cannot write '{}'", path);
  out << root.dump() << '\n';
  ensure(static_cast<bool>(out), "error writing '{}'", path);
}

}  // namespace mato::cli
