// `mato plan` output: the --json line, the Table I row, the CSV file, the final yaw.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <spdlog/fmt/fmt.h>
#include <nlohmann/json.hpp>

#include "mato/check/check.hpp"
#include "mato/consensus/plan_result.hpp"
#include "mato/core/error.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/legs.hpp"
#include "plan_command.hpp"

namespace mato::cli::plan {

namespace {

nlohmann::json residuals_json(const motion::ConsensusResiduals& r) {
  return {{"com", r.com},
          {"ee", r.ee},
          {"am", r.am},
          {"orientation", r.orientation},
          {"inertia", r.inertia}};
}

double yaw_of(const motion::TrajectoryKnot& knot) {
  const Mat3 r = knot.orientation().normalized().toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

}  // namespace

double final_yaw_deg(const motion::Trajectory& trajectory) {
  if (trajectory.empty()) return 0.0;
  double yaw = yaw_of(trajectory.knots.front());
  double previous = yaw;
  for (std::size_t k = 1; k < trajectory.size(); ++k) {
    const double wrapped = yaw_of(trajectory.knots[k]);
    yaw += std::remainder(wrapped - previous,
                          2.0 * std::numbers::pi);  // shortest step: knots are close
    previous = wrapped;
  }
  return yaw * 180.0 / std::numbers::pi;
}

std::string json_line(const Outcome& o) {
  nlohmann::json iterations = nlohmann::json::array();
  for (const IterationLine& it : o.iterations) {
    iterations.push_back({{"cen_s", it.cen_s},
                          {"wbd_s", it.wbd_s},
                          {"residuals", residuals_json(it.residuals)},
                          {"wbd_message", it.wbd_message}});
  }
  const motion::ConsensusResiduals last = consensus::final_residuals(o.iterations);
  nlohmann::json j;
  j["status"] = o.status;
  j["reason"] = o.reason;
  j["cen_s"] = consensus::cen_seconds(o.iterations);
  j["wbd_s"] = consensus::wbd_seconds(o.iterations);
  j["residuals"] = residuals_json(last);
  j["final_yaw_deg"] =
      o.trajectory ? nlohmann::json(final_yaw_deg(*o.trajectory)) : nlohmann::json(nullptr);
  j["iterations"] = iterations;
  return j.dump();
}

std::string table_row(const std::string& motion, int iterations, const Outcome& o,
                      bool with_header) {
  const double cen = consensus::cen_seconds(o.iterations),
               wbd = consensus::wbd_seconds(o.iterations);
  const motion::ConsensusResiduals r = consensus::final_residuals(o.iterations);
  const bool baseline = o.planner != consensus::PlannerKind::Consensus;  // srbm_ik, wbd_only
  const std::string planner = baseline          ? consensus::to_string(o.planner)
                              : iterations == 1 ? "hierarchical"
                              : iterations > 1  ? fmt::format("alternating x{}", iterations)
                                                : "-";  // a named motion that never ran
  std::string out;
  // Times to 0.01 s, every residual to 0.001 in its unit (as the report's Table I).
  if (with_header)
    out += fmt::format("{:<22} {:<16} {:>9} {:>9} {:>9} {:>9} {:>13} {:>9} {:>12}  {}\n", "motion",
                       "planner", "CEN (s)", "WBD (s)", "CoM (m)", "EE (m)", "AM (kg m^2/s)",
                       "rot (rad)", "I (kg m^2)", "status");
  out += fmt::format(
      "{:<22} {:<16} {:>9.2f} {:>9.2f} {:>9.3f} {:>9.3f} {:>13.3f} {:>9.3f} {:>12.3f}  {}", motion,
      planner, cen, wbd, r.com, r.ee, r.am, r.orientation, r.inertia, o.status);
  return out;
}

void write_csv(const motion::Trajectory& trajectory, const std::string& path) {
  std::ofstream out(path);
  ensure(out.good(), "cannot write '{}'", path);
  static const char* kQ[] = {"px", "py", "pz", "qx", "qy", "qz", "qw"};
  static const char* kV[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  static const char* kAxis[] = {"x", "y", "z"};
  out << "t";
  for (const char* n : kQ) out << ',' << n;
  for (int j = 0; j < kNumJoints; ++j) out << ",q" << j;
  for (const char* n : kV) out << ',' << n;
  for (int j = 0; j < kNumJoints; ++j) out << ",dq" << j;
  for (int j = 0; j < kNumJoints; ++j) out << ",tau" << j;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (const char* a : kAxis) out << ",f_" << motion::leg_name(leg) << '_' << a;
  for (const char* n : {"kx", "ky", "kz", "lx", "ly", "lz"}) out << ',' << n;
  for (const char* a : kAxis) out << ",com_" << a;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (const char* a : kAxis) out << ",foot_" << motion::leg_name(leg) << '_' << a;
  for (int leg = 0; leg < kNumLegs; ++leg) out << ",contact_" << motion::leg_name(leg);
  out << '\n';
  for (const motion::TrajectoryKnot& k : trajectory.knots) {
    out << fmt::format("{}", k.time);
    for (int i = 0; i < k.q.size(); ++i) out << fmt::format(",{}", k.q[i]);
    for (int i = 0; i < k.v.size(); ++i) out << fmt::format(",{}", k.v[i]);
    for (int i = 0; i < k.tau.size(); ++i) out << fmt::format(",{}", k.tau[i]);
    for (int leg = 0; leg < kNumLegs; ++leg)
      for (int a = 0; a < 3; ++a) out << fmt::format(",{}", k.forces(a, leg));
    for (int i = 0; i < 6; ++i) out << fmt::format(",{}", k.h[i]);
    for (int a = 0; a < 3; ++a) out << fmt::format(",{}", k.com[a]);
    for (int leg = 0; leg < kNumLegs; ++leg)
      for (int a = 0; a < 3; ++a) out << fmt::format(",{}", k.feet(a, leg));
    for (int leg = 0; leg < kNumLegs; ++leg)
      out << ',' << (k.contacts[static_cast<std::size_t>(leg)] ? 1 : 0);
    out << '\n';
  }
  ensure(out.good(), "error writing '{}'", path);
}

std::string store_variant(int iterations, bool settled, consensus::WeightPolicy weights,
                          consensus::PlannerKind planner) {
  const std::string prefix = weights == consensus::WeightPolicy::Paper ? "paper_" : "";
  if (planner != consensus::PlannerKind::Consensus) return prefix + consensus::to_string(planner);
  if (settled) return prefix + "settled";
  if (iterations == 1) return prefix + "hierarchical";
  if (iterations == 3) return prefix + "alternating";
  return prefix + fmt::format("alternating_x{}", iterations);
}

report::PlanRecord plan_record(const std::string& motion, const std::string& robot,
                               const std::string& variant, const Outcome& o) {
  report::PlanRecord r;
  if (o.record) {
    r = *o.record;
  } else {  // over DDS: what PlanStatus and the Trajectory carried
    r.planner = consensus::to_string(o.planner);
    r.status = o.status;
    r.reason = o.reason;
    for (const IterationLine& it : o.iterations)
      r.iterations.push_back({it.iteration, it.cen_s, it.wbd_s, it.residuals, it.wbd_ran});
    if (o.trajectory) r.trajectory = *o.trajectory;
  }
  r.motion = motion;
  r.robot = !r.trajectory.robot.empty() ? r.trajectory.robot : robot;
  r.variant = variant;
  return r;
}

void check_outcome(Outcome& outcome, const motion::MotionSpec& spec,
                   const std::string& robots_dir) {
  if (!outcome.trajectory) return;
  const model::Robot robot =
      model::load_robot((std::filesystem::path(robots_dir) / (spec.robot + ".yaml")).string());
  outcome.check = check::check_plan(robot, spec, *outcome.trajectory);
}

}  // namespace mato::cli::plan
