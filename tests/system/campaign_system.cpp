// `mato campaign` end to end (issue 22): three perturbed twisting jumps (planned once by the
// campaign, two flights at once), each its own mato-sim + mato-mpc pair on its own DDS domain.
// Checks the pipeline, not the success rate: a row per trial with its seed, the instance
// mato-sim recorded drawn from that seed, a verdict, and figures that agree with the trial's
// own sim log, recomputed here from the raw CSV columns (the yaw turned, uprightness) and from
// physics (the standing robot's foot forces carry the drawn total mass).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "mato/model/algorithms.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/report/flight_log.hpp"

namespace mato::test {
namespace {

namespace fs = std::filesystem;
constexpr Nanoseconds kSecond = 1'000'000'000;
constexpr int kTrials = 3;
constexpr std::uint64_t kSeed = 11;

std::vector<std::map<std::string, std::string>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::size_t k = 0, pos = 0;
    while (pos <= line.size() && k < header.size()) {
      std::string cell;
      if (pos < line.size() && line[pos] == '"') {  // the quoted failure column
        const std::size_t end = line.find('"', pos + 1);
        cell = line.substr(pos + 1, end - pos - 1);
        pos = end + 2;
      } else {
        const std::size_t end = std::min(line.find(',', pos), line.size());
        cell = line.substr(pos, end - pos);
        pos = end + 1;
      }
      row[header[k++]] = cell;
    }
    rows.push_back(row);
  }
  return rows;
}

// Yaw of a quaternion (x y z w), R = Rz Ry Rx.
double yaw(const motion::ConfigVector& q) {
  const double x = q[3], y = q[4], z = q[5], w = q[6];
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

TEST(CampaignSystem, ThreePerturbedTwistingJumpsGiveConsistentRows) {
  const fs::path out = fs::path(MATO_BINARY_DIR) / "campaign_system";
  fs::remove_all(out);
  fs::create_directories(out);
  // --mpc-settings with a top-level key and a controller key, both at their defaults: each
  // trial's mato-mpc.yaml must carry them where mato-mpc reads them (it refuses a misplaced key,
  // and then the trial is not flown).
  const fs::path settings = out / "mpc_settings.yaml";
  // One flow-style root: both parts are re-emitted as block mappings where they belong.
  std::ofstream(settings) << "{estimator: {filter: {slip_gate: 3}}, "
                             "control: {centroidal_mpc: {solve_period: 0.01}}}\n";
  ChildProcess mato(MATO_CLI_EXECUTABLE,
                    {"campaign", "--motion", "twisting_jump", "--trials", std::to_string(kTrials),
                     "--workers", "2", "--seed", std::to_string(kSeed), "--domain-base", "190",
                     "--out", out.string(), "--mpc-settings", settings.string()});
  std::vector<std::string> lines;
  for (auto line = mato.read_line(170 * kSecond); line; line = mato.read_line(170 * kSecond)) {
    std::printf("%s\n", line->c_str());
    lines.push_back(*line);
  }
  ASSERT_EQ(mato.wait_exit(30 * kSecond), 0) << "every trial must be flown";
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("CAMPAIGN motion=twisting_jump"), std::string::npos) << lines.back();
  ASSERT_TRUE(fs::exists(out / "plan.json"));
  ASSERT_TRUE(fs::exists(out / "campaign.md"));
  // The figures beside the tables: three trials draw every knob over three values.
  for (const char* figure : {"campaign_pass_by_friction.svg", "campaign_pass_by_latency.svg",
                             "campaign_yaw_error.svg", "campaign_yaw_error.png"}) {
    EXPECT_TRUE(fs::exists(out / "figures" / figure)) << figure;
  }

  const model::Robot robot =
      model::load_robot(std::string(MATO_DEPLOY_DIR) + "/robots/mini_cheetah.yaml");
  const double nominal_mass = model::total_mass(robot.model);
  const auto rows = read_csv(out / "campaign.csv");
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(kTrials));
  std::set<std::string> masses;
  for (int i = 0; i < kTrials; ++i) {
    const auto& row = rows[static_cast<std::size_t>(i)];
    SCOPED_TRACE("trial " + std::to_string(i));
    EXPECT_EQ(row.at("trial"), std::to_string(i));
    EXPECT_EQ(row.at("seed"), std::to_string(kSeed + i));
    const std::string verdict = row.at("verdict");
    ASSERT_TRUE(verdict == "pass" || verdict == "fail");
    EXPECT_EQ(verdict == "pass", row.at("failure").empty()) << row.at("failure");
    masses.insert(row.at("total_mass_scale"));

    // The instance mato-sim applied was drawn from this trial's seed.
    const fs::path dir =
        out / "trials" / (i < 10 ? "00" + std::to_string(i) : "0" + std::to_string(i));
    {
      std::ifstream config(dir / "mato-mpc.yaml");
      std::stringstream text;
      text << config.rdbuf();
      const std::string yaml = text.str();
      const auto control = yaml.find("\ncontrol:\n");
      const auto mpc = yaml.find("\n  centroidal_mpc:");
      const auto estimator = yaml.find("\nestimator:");
      ASSERT_NE(control, std::string::npos) << yaml;
      EXPECT_NE(mpc, std::string::npos) << yaml;
      EXPECT_GT(mpc, control) << yaml;
      EXPECT_NE(estimator, std::string::npos) << yaml;
      EXPECT_GT(estimator, mpc) << yaml;
    }
    std::ifstream record(dir / "perturbation.json");
    const nlohmann::json p = nlohmann::json::parse(record);
    EXPECT_EQ(p["seed"].get<std::uint64_t>(), kSeed + static_cast<std::uint64_t>(i));
    EXPECT_NEAR(p["total_mass_scale"].get<double>(), std::stod(row.at("total_mass_scale")), 1e-4);

    // The log: plan + 5 s long, from sim time 0.
    const report::FlightLog log = report::load_flight_log((dir / "sim.csv").string(), robot.model);
    ASSERT_FALSE(log.samples.empty());
    const double plan_start = std::stod(row.at("plan_start_s"));
    EXPECT_NEAR(log.samples.back().time, 1.0 + 5.0, 1e-9);
    // Standing before the plan (and before any push: nominal.yaml pushes from 0.5 s on), the
    // feet carry the perturbed robot's weight: the sim really flew the recorded instance.
    std::ifstream raw(dir / "sim.csv");
    std::string header_line, line;
    std::getline(raw, header_line);
    std::vector<std::string> header;
    std::stringstream h(header_line);
    for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
    std::vector<std::size_t> fz;
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k].starts_with("force_") && header[k].ends_with("_z")) fz.push_back(k);
    ASSERT_EQ(fz.size(), 4u);
    double force = 0.0;
    int n = 0;
    while (std::getline(raw, line)) {
      std::vector<std::string> cells;
      std::stringstream c(line);
      for (std::string cell; std::getline(c, cell, ',');) cells.push_back(cell);
      const double t = std::stod(cells[0]);
      if (t < 0.3 || t >= 0.5 || t >= plan_start) continue;
      for (std::size_t k : fz) force += std::stod(cells[k]);
      ++n;
    }
    ASSERT_GT(n, 100);
    const double carried = force / n / 9.81;
    std::printf("trial %d: feet carry %.3f kg before the plan, drawn %.4f x %.3f = %.3f kg\n", i,
                carried, p["total_mass_scale"].get<double>(), nominal_mass,
                p["total_mass_scale"].get<double>() * nominal_mass);
    EXPECT_NEAR(carried, p["total_mass_scale"].get<double>() * nominal_mass, 0.03 * nominal_mass);

    // Yaw turned from the plan's start to the log's end, unwrapped sample by sample, and the
    // worst uprightness: as the row says.
    double turned = 0.0, previous = 0.0, min_up = 1.0;
    bool started = false;
    for (const report::FlightSample& s : log.samples) {
      if (s.time < plan_start - 1e-9) continue;
      const double y = yaw(s.q);
      if (started) turned += std::remainder(y - previous, 2.0 * M_PI);
      previous = y;
      started = true;
      const double x = s.q[3], yq = s.q[4];
      min_up = std::min(min_up, 1.0 - 2.0 * (x * x + yq * yq));
    }
    EXPECT_NEAR(turned * 180.0 / M_PI, std::stod(row.at("yaw_change_deg")), 0.05);
    EXPECT_NEAR(min_up, std::stod(row.at("min_up")), 0.006);
    // A pass needs an upright robot throughout (the criterion is up-axis z >= 0.8).
    if (verdict == "pass") {
      EXPECT_GE(min_up, 0.8);
    }
  }
  EXPECT_EQ(masses.size(), static_cast<std::size_t>(kTrials))
      << "three seeds, three different robots";
}

}  // namespace
}  // namespace mato::test
