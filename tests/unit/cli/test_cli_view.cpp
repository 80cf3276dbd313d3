// `mato view` as a user runs it, without a browser (test_cli_view_browser draws the pages): the
// page's data is the robot model's kinematics of the plan and of a real mato-sim log (the trunk
// where q puts it, the feet where the planner put them, the log's forces at the log's times),
// the spec's terrain (parkour's gap and ramps), capsules for a URDF link drawn by a mesh, and
// every bad input one error naming it with exit status 2.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "view_inputs.hpp"

namespace mato::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// <dir>/index.data.js is "window.MATO_VIEW = {...};".
json view_data(const std::string& dir) {
  const std::string text = read(fs::path(dir) / "index.data.js");
  const std::string prefix = "window.MATO_VIEW = ";
  EXPECT_EQ(text.rfind(prefix, 0), 0u);
  return json::parse(text.substr(prefix.size(), text.rfind(';') - prefix.size()));
}

class CliView : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { inputs_ = new ViewInputs(make_view_inputs("cli_view", 111)); }
  static void TearDownTestSuite() {
    if (inputs_ == nullptr) return;  // SetUpTestSuite failed, and said why
    fs::remove_all(inputs_->dir);
    delete inputs_;
    inputs_ = nullptr;
  }
  static std::string out(const std::string& name) { return inputs_->dir + "/" + name; }
  static ViewInputs* inputs_;
};
ViewInputs* CliView::inputs_ = nullptr;

void expect_refused(const CliResult& r, const std::string& message) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(message));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
}

TEST_F(CliView, ThePagesDataIsTheModelsKinematicsOfThePlanAndTheLog) {
  const std::string dir = out("page");
  const CliResult r =
      run_mato("view " + inputs_->plan + " " + inputs_->sim_log + " --plan-start 0 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("view: " + dir + "/index.html (plan 101 frames, flight "));
  EXPECT_THAT(r.out, HasSubstr("view: open file://" + dir + "/index.html in a browser"));
  for (const char* file : {"index.html", "index.data.js", "three.min.js", "OrbitControls.js",
                           "viewer.js", "viewer.css"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::path(dir) / file)) << file;
  }
  const json view = view_data(dir);
  EXPECT_EQ(view["format"], "mato.view");
  EXPECT_EQ(view["robot"], "mini_cheetah");
  const std::size_t bodies = view["bodies"].size();
  EXPECT_EQ(bodies, 13u);                 // trunk + 12 leg links
  EXPECT_EQ(view["shapes"].size(), 17u);  // the URDF's 17 <visual>s, all boxes, cylinders, spheres
  for (const json& s : view["shapes"]) EXPECT_LT(s["body"].get<std::size_t>(), bodies);
  EXPECT_EQ(view["terrain"]["ground"]["height"], 0.0);

  const json plan = json::parse(read(inputs_->plan));
  const json& track = view["tracks"][0];
  ASSERT_EQ(track["name"], "plan");
  ASSERT_EQ(track["time"].size(), plan["time"].size());
  for (std::size_t k = 0; k < plan["time"].size(); ++k) {
    const json& b = track["bodies"][k];
    const json& q = plan["q"][k];
    ASSERT_EQ(b.size(), 7 * bodies);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(b[i].get<double>(), q[i].get<double>(), 1e-5) << "knot " << k;
    double dot = 0.0;  // q and -q are one rotation
    for (int i = 3; i < 7; ++i) dot += b[i].get<double>() * q[i].get<double>();
    EXPECT_NEAR(std::abs(dot), 1.0, 1e-4) << "knot " << k;
    for (int leg = 0; leg < 4; ++leg) {
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(track["feet"][k][leg][a].get<double>(), plan["feet"][k][leg][a].get<double>(),
                    1e-4)
            << "knot " << k << " leg " << leg;
        EXPECT_NEAR(track["forces"][k][leg][a].get<double>(),
                    plan["forces"][k][leg][a].get<double>(), 1e-4);
      }
      EXPECT_EQ(track["contacts"][k][leg].get<int>() == 1, plan["contacts"][k][leg].get<bool>());
    }
    for (int a = 0; a < 3; ++a)
      EXPECT_GT(track["ellipsoid"][k]["semi_axes"][a].get<double>(), 0.05);
  }

  // The flight: every 10 ms of the log, the forces of the log's row at that time.
  const json& flight = view["tracks"][1];
  ASSERT_EQ(flight["name"], "flight");
  EXPECT_FALSE(flight.contains("ellipsoid"));
  std::ifstream log(inputs_->sim_log);
  std::string line;
  std::getline(log, line);
  std::vector<std::string> header;
  for (std::stringstream s(line); std::getline(s, line, ',');) header.push_back(line);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::map<double, std::vector<std::string>> rows;
  while (std::getline(log, line)) {
    std::vector<std::string> fields;
    for (std::stringstream s(line); std::getline(s, line, ',');) fields.push_back(line);
    rows[std::round(std::stod(fields[column("time")]) * 1e5) / 1e5] = fields;
  }
  EXPECT_GE(flight["time"].size(), 55u);
  int loaded_frames = 0;
  for (std::size_t k = 0; k < flight["time"].size(); ++k) {
    const double t = flight["time"][k].get<double>();
    if (k > 0) {
      EXPECT_NEAR(t - flight["time"][k - 1].get<double>(), 0.01, 1.5e-3);
    }
    ASSERT_TRUE(rows.count(t)) << "no log row at " << t;
    const auto& row = rows.at(t);
    EXPECT_NEAR(flight["bodies"][k][2].get<double>(), std::stod(row[column("base_z")]), 1e-5);
    const double fz = std::stod(row[column("force_FR_z")]);
    EXPECT_NEAR(flight["forces"][k][0][2].get<double>(), fz, 1e-4) << "t " << t;
    EXPECT_EQ(flight["contacts"][k][0].get<int>(), std::stoi(row[column("contact_FR")]))
        << "t " << t;
    if (fz > 5.0) ++loaded_frames;
  }
  EXPECT_GT(loaded_frames, 10);  // it landed: the arrows have something to show
}

TEST_F(CliView, APlanRecordsEllipsoidHasTheSemiAxesOfItsCenSolution) {
  // A plan record (report_store.hpp) around the plan, with semi-axes no fit of I_crb would give.
  const json plan = json::parse(read(inputs_->plan));
  json axes = json::array(), rpy = json::array();
  const auto yaw = [](std::size_t k) { return 0.4 + 0.002 * static_cast<double>(k); };
  for (std::size_t k = 0; k < plan["time"].size(); ++k) {
    axes.push_back({0.3, 0.2, 0.1 + 0.001 * static_cast<double>(k)});
    rpy.push_back({0.0, 0.0, yaw(k)});  // the CEN's orientation gamma: a yaw no fit would give
  }
  const json record = {{"format", "mato.plan"},    {"version", 1},
                       {"motion", plan["motion"]}, {"robot", plan["robot"]},
                       {"planner", "consensus"},   {"variant", "test"},
                       {"status", "done"},         {"reason", ""},
                       {"ellipsoid", true},        {"iterations", json::array()},
                       {"semi_axes", axes},        {"ellipsoid_rpy", rpy},
                       {"trajectory", plan},       {"centroidal_trajectory", nullptr}};
  const std::string path = out("record.json");
  std::ofstream(path) << record.dump();
  const std::string dir = out("record");
  const CliResult r = run_mato("view " + path + " --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json view = view_data(dir);
  const json& track = view["tracks"][0];
  EXPECT_EQ(track["ellipsoid_source"], "cen");
  for (std::size_t k = 0; k < axes.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(track["ellipsoid"][k]["semi_axes"][a].get<double>(), axes[k][a].get<double>(),
                  1e-9)
          << k;
    }
    // Drawn with the record's orientation: the unit quaternion (x, y, z, w) of Rz(yaw), either
    // sign.
    const json& q = track["ellipsoid"][k]["quaternion"];
    const double dot =
        q[2].get<double>() * std::sin(yaw(k) / 2) + q[3].get<double>() * std::cos(yaw(k) / 2);
    EXPECT_NEAR(std::abs(dot), 1.0, 2e-5) << k << ": " << q.dump();  // the page rounds to 1e-5
    EXPECT_NEAR(q[0].get<double>(), 0.0, 1e-5) << k;
    EXPECT_NEAR(q[1].get<double>(), 0.0, 1e-5) << k;
  }
  // The bare plan's are the fit of its I_crb(q).
  const CliResult bare = run_mato("view " + inputs_->plan + " --out " + out("bare"));
  ASSERT_EQ(bare.status, 0) << bare.err;
  EXPECT_EQ(view_data(out("bare"))["tracks"][0]["ellipsoid_source"], "icrb");
}

TEST_F(CliView, TheSpecsTerrainIsTheGroundWithItsGapAndTheRamps) {
  const std::string dir = out("parkour");
  const CliResult r = run_mato("view " + inputs_->plan + " --motion parkour --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json terrain = view_data(dir)["terrain"];
  EXPECT_EQ(terrain["ground"]["gaps"], json::parse("[[0.9, 1.3, -2.0, 2.0]]"));
  const json area = terrain["ground"]["area"];
  EXPECT_LT(area[0].get<double>(), 0.9);
  EXPECT_GT(area[1].get<double>(), 1.3);
  EXPECT_LT(area[2].get<double>(), -2.0);  // the gap is a hole inside the ground drawn
  EXPECT_GT(area[3].get<double>(), 2.0);
  ASSERT_EQ(terrain["inclines"].size(), 2u);
  const json ramp = terrain["inclines"][0]["corners"];
  EXPECT_NEAR(ramp[0][2].get<double>(), 0.0, 1e-5);                        // x = 0.40
  EXPECT_NEAR(ramp[1][2].get<double>(), 0.5 * std::tan(M_PI / 12), 1e-5);  // x = 0.90, 15 deg
  EXPECT_TRUE(terrain["boxes"].empty());
}

TEST_F(CliView, ALinkDrawnByAMeshBecomesCapsulesToItsChildJoints) {
  const fs::path robots = out("mesh_robots");
  fs::create_directories(robots);
  fs::copy_file(fs::path(MATO_DEPLOY_DIR) / "robots/mini_cheetah.yaml",
                robots / "mini_cheetah.yaml");
  std::string urdf = read(fs::path(MATO_DEPLOY_DIR) / "robots/mini_cheetah.urdf");
  const std::string thigh = R"(<box size="0.03 0.03 0.209"/>)";
  const std::size_t at = urdf.find(thigh);  // the FR thigh's, the first in the file
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, thigh.size(), R"(<mesh filename="package://mini_cheetah/thigh.stl"/>)");
  std::ofstream(robots / "mini_cheetah.urdf") << urdf;
  const std::string dir = out("mesh");
  const CliResult r =
      run_mato("view " + inputs_->plan + " --robots " + robots.string() + " --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  int capsules = 0;
  const json view = view_data(dir);
  for (const json& s : view["shapes"]) {
    if (s["kind"] != "capsule") continue;
    ++capsules;
    EXPECT_EQ(s["link"], "FR_thigh");
    EXPECT_NEAR(s["size"][2].get<double>(), 0.209, 1e-5);  // to the knee joint
  }
  // One capsule per child joint of FR_thigh: the knee, and the fixed mount of its knee rotor
  // (at the link origin: no length, so no capsule).
  EXPECT_EQ(capsules, 1);
}

TEST_F(CliView, TheReportLinksTheReplayOfEachStoredFlight) {
  const fs::path flight = out("store/flights/twisting_jump.drop");
  fs::create_directories(flight);
  fs::copy_file(inputs_->plan, flight / "plan.json");
  fs::copy_file(inputs_->sim_log, flight / "sim.csv");
  std::ofstream(flight / "flight.json")
      << json{{"motion", "twisting_jump"}, {"controller", "none"}, {"robot", "mini_cheetah"},
              {"plan_start_s", 0.0},       {"plan", "plan.json"},  {"log", "sim.csv"}};
  // A flight of a motion whose spec is not in the deploy directory keeps its row, without a replay.
  const fs::path elsewhere = out("store/flights/elsewhere");
  fs::create_directories(elsewhere);
  fs::copy_file(inputs_->plan, elsewhere / "plan.json");
  fs::copy_file(inputs_->sim_log, elsewhere / "sim.csv");
  std::ofstream(elsewhere / "flight.json")
      << json{{"motion", "cli_elsewhere"}, {"controller", "none"}, {"robot", "mini_cheetah"},
              {"plan_start_s", 0.0},       {"plan", "plan.json"},  {"log", "sim.csv"}};
  const CliResult r = run_mato("report --store " + out("store") + " --deploy " + MATO_DEPLOY_DIR);
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path report = out("store/report");
  EXPECT_THAT(read(report / "index.html"),
              HasSubstr("<p>no 3D replay of cli_elsewhere with none: motion file '"));
  EXPECT_FALSE(fs::exists(report / "view/elsewhere.html"));
  EXPECT_THAT(read(report / "index.html"),
              HasSubstr("<a href=\"view/twisting_jump.drop.html\">twisting_jump with none</a>"));
  EXPECT_THAT(read(report / "results.md"),
              HasSubstr("3D replay of twisting_jump with none: view/twisting_jump.drop.html"));
  for (const char* file :
       {"twisting_jump.drop.html", "three.min.js", "OrbitControls.js", "viewer.js", "viewer.css"}) {
    EXPECT_TRUE(fs::is_regular_file(report / "view" / file)) << file;
  }
  EXPECT_THAT(read(report / "view/twisting_jump.drop.html"),
              HasSubstr("<script src=\"twisting_jump.drop.data.js\">"));
  const std::string data = read(report / "view/twisting_jump.drop.data.js");
  const json view = json::parse(data.substr(data.find('{'), data.rfind(';') - data.find('{')));
  ASSERT_EQ(view["tracks"].size(), 2u);
  EXPECT_EQ(view["tracks"][1]["source"], (flight / "sim.csv").string());
}

TEST_F(CliView, EveryBadInputIsOneErrorNamingItAndExitTwo) {
  expect_refused(run_mato("view /nonexistent/plan.json"),
                 "input '/nonexistent/plan.json' does not exist");
  const std::string bad = write_temp_file("cli_view_bad", "{not json", ".json");
  const CliResult malformed = run_mato("view " + bad);
  expect_refused(malformed, bad);
  expect_refused(run_mato("view " + inputs_->plan + " --motion canter_a1"),
                 "is for robot 'mini_cheetah', motion spec");
  expect_refused(run_mato("view " + inputs_->sim_log), "alone has no plan");
  expect_refused(run_mato("view " + inputs_->plan + " " + inputs_->sim_log),
                 "--plan-start S gives the sim time");
  expect_refused(run_mato("view " + inputs_->plan + " " + inputs_->plan), "two plans given");

  // A log with a field that is not a number, on its third line.
  std::ifstream in(inputs_->sim_log);
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  const std::string broken = write_temp_file(
      "cli_view_log", header + "\n" + first + "\nabc" + second.substr(second.find(',')) + "\n",
      ".csv");
  expect_refused(run_mato("view " + inputs_->plan + " " + broken + " --plan-start 0"),
                 "line 3 column 1: 'abc' is not a number");

  const fs::path folder = out("empty_flight");
  fs::create_directories(folder);
  expect_refused(run_mato("view " + folder.string()), "no flight.json in it");
  std::ofstream(folder / "flight.json")
      << json{{"motion", "twisting_jump"}, {"controller", "c"},      {"robot", "a1"},
              {"plan_start_s", 0.0},       {"plan", "../plan.json"}, {"log", "../drop.csv"}};
  expect_refused(run_mato("view " + folder.string()), "is of robot 'a1', plan");
  EXPECT_EQ(run_mato("view").status, 2);
  EXPECT_EQ(run_mato("view " + inputs_->plan + " --tail -1").status, 2);
}

}  // namespace
}  // namespace mato::test
