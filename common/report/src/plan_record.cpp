#include "mato/report/plan_record.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mato/core/error.hpp"
#include "mato/motion/trajectory_json.hpp"

namespace mato::report {
namespace {

using nlohmann::json;

// An inertia residual that was not measured (NaN) is written as null.
json residuals_json(const motion::ConsensusResiduals& r) {
  return {{"com", r.com},
          {"ee", r.ee},
          {"am", r.am},
          {"orientation", r.orientation},
          {"inertia", std::isfinite(r.inertia) ? json(r.inertia) : json()}};
}

// Records written before the orientation residual existed read it as 0; before the inertia
// residual existed (or with it null), the inertia as NaN: not measured, which no table shows as
// an agreement.
motion::ConsensusResiduals residuals_from(const json& j) {
  const auto inertia = j.find("inertia");
  return {j.at("com").get<double>(), j.at("ee").get<double>(), j.at("am").get<double>(),
          j.value("orientation", 0.0),
          inertia != j.end() && !inertia->is_null() ? inertia->get<double>()
                                                    : std::numeric_limits<double>::quiet_NaN()};
}

}  // namespace

PlanRecord record_of(const consensus::PlanResult& result, const std::string& variant) {
  PlanRecord r;
  r.motion = result.trajectory.motion.empty() ? result.centroidal_trajectory.motion
                                              : result.trajectory.motion;
  r.robot = result.trajectory.robot.empty() ? result.centroidal_trajectory.robot
                                            : result.trajectory.robot;
  r.planner = consensus::to_string(result.planner);
  r.variant = variant;
  r.status = consensus::to_string(result.status);
  r.reason = result.reason;
  r.ellipsoid = result.ellipsoid;
  for (const auto& it : result.iterations) {
    r.iterations.push_back({it.iteration, it.cen_s, it.wbd_s, it.residuals, it.wbd_ran});
  }
  r.semi_axes = result.semi_axes;
  for (const centroidal::CentroidalKnot& k : result.centroidal.knots)
    r.ellipsoid_rpy.push_back(k.ellipsoid_rpy);
  r.trajectory = result.trajectory;
  if (!result.centroidal_trajectory.empty()) r.centroidal_trajectory = result.centroidal_trajectory;
  return r;
}

std::string plan_record_to_json(const PlanRecord& r, int indent) {
  json j;
  j["format"] = "mato.plan";
  j["version"] = 1;
  j["motion"] = r.motion;
  j["robot"] = r.robot;
  j["planner"] = r.planner;
  j["variant"] = r.variant;
  j["status"] = r.status;
  j["reason"] = r.reason;
  j["ellipsoid"] = r.ellipsoid;
  j["cen_s"] = r.cen_seconds();
  j["wbd_s"] = r.wbd_seconds();
  j["residuals"] = residuals_json(r.final_residuals());
  j["iterations"] = json::array();
  for (const auto& it : r.iterations) {
    j["iterations"].push_back({{"iteration", it.iteration},
                               {"cen_s", it.cen_s},
                               {"wbd_s", it.wbd_s},
                               {"wbd_ran", it.wbd_ran},
                               {"residuals", residuals_json(it.residuals)}});
  }
  j["semi_axes"] = json::array();
  for (const Vec3& e : r.semi_axes) j["semi_axes"].push_back({e.x(), e.y(), e.z()});
  j["ellipsoid_rpy"] = json::array();
  for (const Vec3& g : r.ellipsoid_rpy) j["ellipsoid_rpy"].push_back({g.x(), g.y(), g.z()});
  j["trajectory"] =
      r.trajectory.empty() ? json() : json::parse(motion::trajectory_to_json(r.trajectory));
  j["centroidal_trajectory"] =
      r.centroidal_trajectory ? json::parse(motion::trajectory_to_json(*r.centroidal_trajectory))
                              : json();
  return j.dump(indent);
}

PlanRecord plan_record_from_json(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    fail("plan record '{}': not JSON: {}", source, e.what());
  }
  ensure(j.is_object() && j.value("format", "") == "mato.plan",
         "plan record '{}': no \"format\": \"mato.plan\"", source);
  ensure(j.value("version", 0) == 1, "plan record '{}': version {} (this build reads 1)", source,
         j.value("version", 0));
  PlanRecord r;
  try {
    r.motion = j.at("motion").get<std::string>();
    r.robot = j.at("robot").get<std::string>();
    r.planner = j.at("planner").get<std::string>();
    r.variant = j.at("variant").get<std::string>();
    r.status = j.at("status").get<std::string>();
    r.reason = j.at("reason").get<std::string>();
    r.ellipsoid = j.at("ellipsoid").get<bool>();
    for (const auto& it : j.at("iterations")) {
      // Records written before "wbd_ran" existed count every iteration, as they were read then.
      r.iterations.push_back({it.at("iteration").get<int>(), it.at("cen_s").get<double>(),
                              it.at("wbd_s").get<double>(), residuals_from(it.at("residuals")),
                              it.value("wbd_ran", true)});
    }
    for (const auto& e : j.at("semi_axes"))
      r.semi_axes.emplace_back(e.at(0).get<double>(), e.at(1).get<double>(), e.at(2).get<double>());
    // Records written before the orientation was stored have none.
    for (const auto& g : j.value("ellipsoid_rpy", json::array()))
      r.ellipsoid_rpy.emplace_back(g.at(0).get<double>(), g.at(1).get<double>(),
                                   g.at(2).get<double>());
  } catch (const json::exception& e) {
    fail("plan record '{}': {}", source, e.what());
  }
  ensure(r.ellipsoid_rpy.empty() || r.ellipsoid_rpy.size() == r.semi_axes.size(),
         "plan record '{}': {} ellipsoid orientations for {} semi-axes", source,
         r.ellipsoid_rpy.size(), r.semi_axes.size());
  if (!j.at("trajectory").is_null())
    r.trajectory = motion::trajectory_from_json(j.at("trajectory").dump(), source + ": trajectory");
  if (!j.at("centroidal_trajectory").is_null()) {
    r.centroidal_trajectory = motion::trajectory_from_json(j.at("centroidal_trajectory").dump(),
                                                           source + ": centroidal_trajectory");
  }
  return r;
}

void save_plan_record(const PlanRecord& record, const std::string& path) {
  std::ofstream out(path);
  ensure(out.good(), "plan record: cannot write '{}'", path);
  out << plan_record_to_json(record) << '\n';
  ensure(out.good(), "plan record: writing '{}' failed", path);
}

PlanRecord load_plan_record(const std::string& path) {
  std::ifstream in(path);
  ensure(in.good(), "plan record '{}': cannot open", path);
  std::stringstream text;
  text << in.rdbuf();
  return plan_record_from_json(text.str(), path);
}

}  // namespace mato::report
