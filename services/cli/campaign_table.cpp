#include "campaign_table.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <spdlog/fmt/fmt.h>
#include <nlohmann/json.hpp>

#include "mato/core/error.hpp"

namespace mato::cli::campaign {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

const char* kColumns =
    "trial,seed,domain,total_mass_scale,friction,torque_limit_scale,ground_height_mm,push_Ns,push_time_s,"
    "latency_ms,sensor_noise,verdict,yaw_change_deg,planned_yaw_deg,yaw_error_deg,xy_error_m,min_up,"
    "max_yaw_error_deg,max_com_error_m,max_am_error,plan_start_s,wall_s,failure";

std::string csv_text(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double x, int digits) {
  return std::isfinite(x) ? fmt::format("{:.{}f}", x, digits) : "nan";
}

// The CSV columns the figures need (write_csv writes more).
const char* kNeeded[] = {"total_mass_scale", "friction", "torque_limit_scale",
                         "ground_height_mm", "push_Ns",  "latency_ms",
                         "sensor_noise",     "verdict",  "yaw_error_deg"};

double parse_number(const std::string& text, const std::string& path, int line,
                    const std::string& column) {
  if (text == "nan") return kNan;
  std::size_t used = 0;
  double x = kNan;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  ensure(used == text.size() && !text.empty(), "{}:{}: column {} is '{}', not a number", path, line,
         column, text);
  return x;
}

}  // namespace

PerturbationSummary summarise(const std::string& perturbation_json) {
  PerturbationSummary s{kNan, kNan, kNan, kNan, kNan, kNan, kNan, kNan};
  if (perturbation_json.empty()) return s;
  const nlohmann::json j = nlohmann::json::parse(perturbation_json, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return s;
  const auto get = [&](const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNan;
  };
  s.total_mass_scale = get("total_mass_scale");
  s.friction = get("friction");
  s.torque_limit_scale = get("torque_limit_scale");
  s.ground_height = get("ground_height");
  s.push_time = get("push_time");
  s.latency = get("latency");
  s.sensor_noise = get("sensor_noise");
  if (j.contains("push_impulse") && j["push_impulse"].is_array() && j["push_impulse"].size() == 3) {
    double sq = 0.0;
    for (const auto& x : j["push_impulse"]) sq += x.get<double>() * x.get<double>();
    s.push_impulse = std::sqrt(sq);
  }
  return s;
}

void write_csv(const std::vector<TrialResult>& results, const std::string& path) {
  std::ofstream out(path);
  out << kColumns << '\n';
  for (const TrialResult& r : results) {
    const PerturbationSummary p = summarise(r.perturbation_json);
    const report::FlightMetrics& m = r.metrics;
    out << r.trial << ',' << r.seed << ',' << r.domain << ',' << number(p.total_mass_scale, 4)
        << ',' << number(p.friction, 3) << ',' << number(p.torque_limit_scale, 4) << ','
        << number(1e3 * p.ground_height, 2) << ',' << number(p.push_impulse, 3) << ','
        << number(p.push_time, 3) << ',' << number(1e3 * p.latency, 2) << ','
        << number(p.sensor_noise, 2) << ',' << (m.verdict ? "pass" : "fail") << ','
        << number(r.flown ? m.yaw_change_deg : kNan, 2) << ','
        << number(r.flown ? m.planned_yaw_change_deg : kNan, 2) << ','
        << number(r.flown ? m.yaw_error_deg : kNan, 2) << ','
        << number(r.flown ? m.xy_error : kNan, 4) << ',' << number(r.flown ? m.min_up : kNan, 3)
        << ',' << number(r.flown ? m.max_yaw_error_deg : kNan, 2) << ','
        << number(r.flown ? m.max_com_error : kNan, 4) << ','
        << number(r.flown ? m.max_angular_momentum_error : kNan, 3) << ','
        << number(r.plan_start, 3) << ',' << number(r.wall_seconds, 1) << ',' << csv_text(m.failure)
        << '\n';
  }
  ensure(out.good(), "cannot write '{}'", path);
}

void write_markdown(const std::vector<TrialResult>& results, const std::string& title,
                    const std::string& path) {
  std::ofstream out(path);
  out << "# " << title << "\n\n"
      << tally(points_of(results)) << ".\n\n"
      << "| trial | seed | mass x | mu | torque x | ground mm | push N s @ s | latency ms | verdict | yaw deg (plan) "
         "| yaw err deg | xy err m | min up | worst yaw / CoM / AM err | failure |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const TrialResult& r : results) {
    const PerturbationSummary p = summarise(r.perturbation_json);
    const report::FlightMetrics& m = r.metrics;
    const auto flown = [&](double x, int d) { return number(r.flown ? x : kNan, d); };
    out << "| " << r.trial << " | " << r.seed << " | " << number(p.total_mass_scale, 3) << " | "
        << number(p.friction, 2) << " | " << number(p.torque_limit_scale, 3) << " | "
        << number(1e3 * p.ground_height, 1) << " | " << number(p.push_impulse, 2) << " @ "
        << number(p.push_time, 2) << " | " << number(1e3 * p.latency, 1) << " | "
        << (m.verdict ? "pass" : "**fail**") << " | " << flown(m.yaw_change_deg, 1) << " ("
        << flown(m.planned_yaw_change_deg, 1) << ") | " << flown(m.yaw_error_deg, 1) << " | "
        << flown(m.xy_error, 3) << " | " << flown(m.min_up, 2) << " | "
        << flown(m.max_yaw_error_deg, 1) << " / " << flown(m.max_com_error, 3) << " / "
        << flown(m.max_angular_momentum_error, 2) << " | " << m.failure << " |\n";
  }
  ensure(out.good(), "cannot write '{}'", path);
}

TrialPoint point_of(const TrialResult& r) {
  TrialPoint p;
  p.perturbation = summarise(r.perturbation_json);
  p.flown = r.flown;
  p.pass = r.metrics.verdict;
  p.yaw_error_deg = r.flown ? r.metrics.yaw_error_deg : kNan;
  return p;
}

std::vector<TrialPoint> points_of(const std::vector<TrialResult>& results) {
  std::vector<TrialPoint> points;
  for (const TrialResult& r : results) points.push_back(point_of(r));
  return points;
}

std::vector<TrialPoint> read_csv(const std::string& path) {
  std::ifstream in(path);
  ensure(in.good(), "campaign table '{}' cannot be read", path);
  std::string header;
  std::getline(in, header);
  std::map<std::string, std::size_t> column;
  {
    std::stringstream ss(header);
    std::string name;
    for (std::size_t i = 0; std::getline(ss, name, ','); ++i) column[name] = i;
  }
  for (const char* name : kNeeded) {
    ensure(column.count(name) == 1, "{}:1: no column '{}' (not a mato campaign table?)", path,
           name);
  }
  std::vector<TrialPoint> points;
  std::string row;
  for (int line = 2; std::getline(in, row); ++line) {
    if (row.empty()) continue;
    // Every needed column comes before the quoted failure text, which may hold commas.
    const std::size_t quote = row.find('"');
    std::stringstream ss(row.substr(0, quote));
    std::vector<std::string> cells;
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    const auto cell = [&](const char* name) -> const std::string& {
      const std::size_t i = column.at(name);
      ensure(i < cells.size(), "{}:{}: the row has {} cells, column {} is number {}", path, line,
             cells.size(), name, i + 1);
      return cells[i];
    };
    const auto number = [&](const char* name) {
      return parse_number(cell(name), path, line, name);
    };
    TrialPoint p;
    PerturbationSummary& s = p.perturbation;
    s.total_mass_scale = number("total_mass_scale");
    s.friction = number("friction");
    s.torque_limit_scale = number("torque_limit_scale");
    s.ground_height = 1e-3 * number("ground_height_mm");
    s.push_impulse = number("push_Ns");
    s.push_time = column.count("push_time_s") ? number("push_time_s") : kNan;
    s.latency = 1e-3 * number("latency_ms");
    s.sensor_noise = number("sensor_noise");
    const std::string& verdict = cell("verdict");
    ensure(verdict == "pass" || verdict == "fail", "{}:{}: verdict is '{}', not pass or fail", path,
           line, verdict);
    p.pass = verdict == "pass";
    p.yaw_error_deg = number("yaw_error_deg");
    p.flown = std::isfinite(p.yaw_error_deg);
    points.push_back(p);
  }
  return points;
}

std::string tally(const std::vector<TrialPoint>& points) {
  int pass = 0, flown = 0;
  for (const TrialPoint& p : points) {
    pass += p.pass ? 1 : 0;
    flown += p.flown ? 1 : 0;
  }
  const double percent = points.empty() ? 0.0 : 100.0 * pass / static_cast<double>(points.size());
  return fmt::format("{} of {} trials pass ({:.0f} %), {} flown to the end", pass, points.size(),
                     percent, flown);
}

}  // namespace mato::cli::campaign
