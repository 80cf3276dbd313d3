// `mato model` checked from the outside: the binary's JSON against hand computations, the URDF
// itself (parsed here with urdfdom), algebraic identities and finite differences.
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;
using mato::test::run_mato;
using nlohmann::json;

const std::string kRobots = std::string(MATO_DEPLOY_DIR) + "/robots/";

// Base box, a shoulder (about y) carrying an arm with a massive tip welded on by a fixed joint,
// an elbow (about x) carrying a forearm, and a massless marker frame on the base.
constexpr const char* kArmUrdf = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="body">
    <inertial><origin xyz="0.1 0 0"/><mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>
  </link>
  <joint name="marker_fixed" type="fixed"><parent link="body"/><child link="marker"/><origin xyz="0 0.1 0"/></joint>
  <link name="marker"/>
  <joint name="shoulder" type="revolute"><parent link="body"/><child link="upper"/><origin xyz="0.2 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="5"/></joint>
  <link name="upper">
    <inertial><origin xyz="0 0 -0.3"/><mass value="1.0"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="tip_fixed" type="fixed"><parent link="upper"/><child link="tip"/><origin xyz="0 0 -0.5"/></joint>
  <link name="tip">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
  </link>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="forearm"/><origin xyz="0 0 -0.5"/>
    <axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="10" velocity="5"/></joint>
  <link name="forearm">
    <inertial><origin xyz="0 0 -0.2"/><mass value="0.3"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0005"/></inertial>
  </link>
</robot>
)";

VectorXd vec(const json& j) {
  VectorXd out(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) out[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  return out;
}

MatrixXd mat(const json& j) {
  MatrixXd out(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(j[0].size()));
  for (std::size_t r = 0; r < j.size(); ++r)
    out.row(static_cast<Eigen::Index>(r)) = vec(j[r]).transpose();
  return out;
}

std::string state_line(const VectorXd& q, const VectorXd& v = {}, const VectorXd& a = {}) {
  json j;
  j["q"] = std::vector<double>(q.data(), q.data() + q.size());
  if (v.size()) j["v"] = std::vector<double>(v.data(), v.data() + v.size());
  if (a.size()) j["a"] = std::vector<double>(a.data(), a.data() + a.size());
  return j.dump() + "\n";
}

// Runs `mato model <args> --eval` on the states and returns one JSON object per state.
std::vector<json> eval_states(const std::string& args, const std::vector<std::string>& lines) {
  std::string input;
  for (const auto& l : lines) input += l;
  const auto result = run_mato("model " + args + " --eval", input);
  EXPECT_EQ(result.status, 0) << result.err;
  std::vector<json> out;
  for (const auto& l : result.out_lines()) out.push_back(json::parse(l));
  EXPECT_EQ(out.size(), lines.size()) << result.err;
  return out;
}

// Test-side manifold step, written from the convention in --help: p + dp, exp(dtheta) R, q_j + dq.
VectorXd step(const VectorXd& q, const VectorXd& dv) {
  VectorXd out = q;
  out.head<3>() += dv.head<3>();
  const Vector3d w = dv.segment<3>(3);
  const Quaterniond r(q[6], q[3], q[4], q[5]);
  const double angle = w.norm();
  const Quaterniond dr =
      angle > 0 ? Quaterniond(Eigen::AngleAxisd(angle, w / angle)) : Quaterniond::Identity();
  const Quaterniond next = (dr * r).normalized();
  out.segment<4>(3) << next.x(), next.y(), next.z(), next.w();
  out.tail(q.size() - 7) += dv.tail(dv.size() - 6);
  return out;
}

VectorXd base_pose(const Vector3d& p, const Quaterniond& r, const VectorXd& joints) {
  VectorXd q(7 + joints.size());
  q << p, r.x(), r.y(), r.z(), r.w(), joints;
  return q;
}

// The URDF read independently of mato::model: total mass and the CoM at the zero pose (all
// link origins of the shipped robots are translations only, which this checks).
struct UrdfFacts {
  double mass = 0;
  Vector3d com = Vector3d::Zero();
};

UrdfFacts urdf_facts(const std::string& path) {
  const auto urdf = urdf::parseURDFFile(path);
  EXPECT_TRUE(urdf);
  UrdfFacts facts;
  Vector3d moment = Vector3d::Zero();
  std::function<void(const urdf::LinkConstSharedPtr&, const Vector3d&)> visit =
      [&](const urdf::LinkConstSharedPtr& link, const Vector3d& origin) {
        if (link->inertial) {
          const auto& c = link->inertial->origin.position;
          facts.mass += link->inertial->mass;
          moment += link->inertial->mass * (origin + Vector3d(c.x, c.y, c.z));
        }
        for (const auto& child : link->child_links) {
          const auto& pose = child->parent_joint->parent_to_joint_origin_transform;
          double x, y, z, w;
          pose.rotation.getQuaternion(x, y, z, w);
          EXPECT_NEAR(w, 1.0, 1e-12) << child->name << " has a rotated origin";
          visit(child, origin + Vector3d(pose.position.x, pose.position.y, pose.position.z));
        }
      };
  visit(urdf->getRoot(), Vector3d::Zero());
  facts.com = moment / facts.mass;
  return facts;
}

// ------------------------------------------------------------------------------------------

std::string arm_urdf_path() {
  static const std::string path = mato::test::write_temp_file("mato_test_arm", kArmUrdf, ".urdf");
  return path;
}

class RemoveTemporaryFiles : public ::testing::Environment {
 public:
  void TearDown() override {
    fprintf(stderr, "TD %s %d\n", arm_urdf_path().c_str(),
            (int)std::filesystem::remove(arm_urdf_path()));
  }
};
[[maybe_unused]] const auto* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new RemoveTemporaryFiles);

TEST(ArmModel, MassComAndFramesMatchHandComputation) {
  const double s = std::sin(0.5), c = std::cos(0.5);
  const Quaterniond yaw90(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
  VectorXd joints(2);
  joints << 0.5, 0.0;
  const auto out =
      eval_states(arm_urdf_path(),
                  {state_line(base_pose({0, 0, 0}, Quaterniond::Identity(), VectorXd::Zero(2))),
                   state_line(base_pose({0.3, -0.2, 1.0}, yaw90, joints))});
  ASSERT_EQ(out.size(), 2u);
  // 2 + 1 + 0.5 (welded tip) + 0.3 kg.
  EXPECT_NEAR(out[0]["mass"].get<double>(), 3.8, 1e-12);
  EXPECT_THAT(out[0]["joints"].get<std::vector<std::string>>(),
              ::testing::ElementsAre("shoulder", "elbow"));
  // Zero pose: sum m c = 2 (0.1, 0, 0) + 1 (0.2, 0, -0.3) + 0.5 (0.2, 0, -0.5) + 0.3 (0.2, 0,
  // -0.7).
  EXPECT_TRUE(vec(out[0]["com"]).isApprox(Vector3d(0.56, 0, -0.76) / 3.8, 1e-12)) << out[0]["com"];
  // Shoulder 0.5 rad about y swings the arm points (0, 0, -d) to (0.2 - d sin, 0, -d cos); the
  // base is yawed 90 deg ((x, y, z) -> (-y, x, z)) and moved to (0.3, -0.2, 1).
  const Vector3d com_local(0.56 - 0.76 * s, 0, -0.76 * c);
  const Vector3d com_world = Vector3d(0.3, -0.2, 1.0) + yaw90 * (com_local / 3.8);
  EXPECT_TRUE(vec(out[1]["com"]).isApprox(com_world, 1e-12)) << out[1]["com"];
  const auto& frames = out[1]["frames"];
  EXPECT_TRUE(
      vec(frames["tip"]).isApprox(Vector3d(0.3, -0.2 + 0.2 - 0.5 * s, 1.0 - 0.5 * c), 1e-12));
  EXPECT_TRUE(vec(frames["marker"]).isApprox(Vector3d(0.2, -0.2, 1.0), 1e-12));
  EXPECT_TRUE(vec(frames["body"]).isApprox(Vector3d(0.3, -0.2, 1.0), 1e-12));
  EXPECT_TRUE(vec(out[1]["gravity"]).isApprox(Vector3d(0, 0, -9.81)));
}

// ------------------------------------------------------------------------------------------
// Identities and finite differences, on the test arm and on both shipped robots.

struct Case {
  std::string name;
  std::string args;  // urdf [--robot yaml]
  int num_joints;
};

class Dynamics : public ::testing::TestWithParam<Case> {
 protected:
  std::string args() const { return GetParam().args.empty() ? arm_urdf_path() : GetParam().args; }
  // A generic state: tilted, moving base and joints away from any symmetry.
  VectorXd q() const {
    const int n = GetParam().num_joints;
    VectorXd joints(n);
    for (int i = 0; i < n; ++i) joints[i] = 0.3 * std::sin(1.3 * i + 0.4);
    const Quaterniond r = Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1, -2, 0.5).normalized()));
    return base_pose({0.1, -0.3, 0.5}, r, joints);
  }
  VectorXd v() const {
    VectorXd out(6 + GetParam().num_joints);
    for (Eigen::Index i = 0; i < out.size(); ++i)
      out[i] = std::cos(0.9 * static_cast<double>(i) + 0.2);
    return out;
  }
};

TEST_P(Dynamics, MassMatrixSymmetricPositiveDefiniteAndTranslationBlockIsMass) {
  const auto out = eval_states(args(), {state_line(q(), v())});
  const MatrixXd M = mat(out[0]["M"]);
  const double m = out[0]["mass"].get<double>();
  ASSERT_EQ(M.rows(), 6 + GetParam().num_joints);
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
  // Kinetic energy of a pure base translation is m |dp/dt|^2 / 2.
  EXPECT_TRUE((M.topLeftCorner<3, 3>().isApprox(m * Eigen::Matrix3d::Identity(), 1e-12)));
}

TEST_P(Dynamics, MomentumIsAvAndLinearMomentumIsMassTimesComRate) {
  const double eps = 1e-6;
  const VectorXd q0 = q(), v0 = v();
  const auto out = eval_states(args(), {state_line(q0, v0), state_line(step(q0, eps * v0)),
                                        state_line(step(q0, -eps * v0))});
  const MatrixXd A = mat(out[0]["A"]);
  const VectorXd h = vec(out[0]["h"]);
  const double m = out[0]["mass"].get<double>();
  EXPECT_LT((A * v0 - h).norm(), 1e-10 * (1 + h.norm()));
  // Base translation columns: linear momentum m I, no angular momentum about the CoM.
  EXPECT_TRUE((A.block<3, 3>(0, 0).isApprox(m * Eigen::Matrix3d::Identity(), 1e-12)));
  EXPECT_LT((A.block<3, 3>(3, 0).norm()), 1e-12);
  const Vector3d com_rate = (vec(out[1]["com"]) - vec(out[2]["com"])) / (2 * eps);
  EXPECT_LT((h.head<3>() - m * com_rate).norm(), 1e-6 * (1 + h.head<3>().norm()));
}

TEST_P(Dynamics, StaticTorqueIsGradientOfPotentialEnergy) {
  const double eps = 1e-5;
  const VectorXd q0 = q();
  const int nv = 6 + GetParam().num_joints;
  std::vector<std::string> lines{state_line(q0)};
  for (int i = 0; i < nv; ++i) {
    const VectorXd e = VectorXd::Unit(nv, i) * eps;
    lines.push_back(state_line(step(q0, e)));
    lines.push_back(state_line(step(q0, -e)));
  }
  const auto out = eval_states(args(), lines);
  ASSERT_EQ(out.size(), lines.size());
  const double m = out[0]["mass"].get<double>();
  const Vector3d g = vec(out[0]["gravity"]);
  const auto energy = [&](const json& j) { return -m * g.dot(vec(j["com"])); };
  const VectorXd tau = vec(out[0]["tau"]);
  for (int i = 0; i < nv; ++i) {
    const double gradient = (energy(out[1 + 2 * i]) - energy(out[2 + 2 * i])) / (2 * eps);
    EXPECT_NEAR(tau[i], gradient, 1e-6 * (1 + std::abs(gradient))) << "dof " << i;
  }
}

TEST_P(Dynamics, TorqueIsAffineInAccelerationWithSlopeM) {
  const VectorXd q0 = q(), v0 = v();
  VectorXd a(v0.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) a[i] = std::sin(2.1 * static_cast<double>(i));
  const auto out = eval_states(args(), {state_line(q0, v0, a), state_line(q0, v0)});
  const VectorXd difference = vec(out[0]["tau"]) - vec(out[1]["tau"]);
  EXPECT_LT((difference - mat(out[0]["M"]) * a).norm(), 1e-10 * (1 + difference.norm()));
}

TEST_P(Dynamics, ZeroGravityOptionRemovesStaticTorque) {
  const auto result = run_mato("model " + args() + " --eval --gravity 0 0 0", state_line(q()));
  ASSERT_EQ(result.status, 0) << result.err;
  const json out = json::parse(result.out_lines().at(0));
  EXPECT_EQ(vec(out["gravity"]), Vector3d::Zero());
  EXPECT_LT(vec(out["tau"]).norm(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Models, Dynamics,
    ::testing::Values(Case{"arm", "", 2}, Case{"mini_cheetah", kRobots + "mini_cheetah.urdf", 12},
                      Case{"a1_with_yaml", kRobots + "a1.urdf --robot " + kRobots + "a1.yaml", 12}),
    [](const auto& test_info) { return test_info.param.name; });

// ------------------------------------------------------------------------------------------
// The shipped robot files.

struct Robot {
  std::string name;
  double mass;  // robots.md: Mini Cheetah 8.912 with rotors, A1 12.453
};

class ShippedRobot : public ::testing::TestWithParam<Robot> {};

TEST_P(ShippedRobot, MassAndZeroPoseComMatchTheUrdf) {
  const std::string urdf = kRobots + GetParam().name + ".urdf";
  const UrdfFacts facts = urdf_facts(urdf);
  EXPECT_NEAR(facts.mass, GetParam().mass, 1e-9);
  const auto out = eval_states(
      urdf, {state_line(base_pose({0, 0, 0}, Quaterniond::Identity(), VectorXd::Zero(12)))});
  EXPECT_NEAR(out[0]["mass"].get<double>(), facts.mass, 1e-12);
  EXPECT_TRUE(vec(out[0]["com"]).isApprox(facts.com, 1e-12)) << out[0]["com"];
}

TEST_P(ShippedRobot, StandingPosePutsFeetUnderTheHipsOnTheGround) {
  const std::string name = GetParam().name;
  const YAML::Node yaml = YAML::LoadFile(kRobots + name + ".yaml");
  const auto joints = yaml["standing_pose"]["joints"].as<std::vector<double>>();
  const double height = yaml["standing_pose"]["base_height"].as<double>();
  const double radius = yaml["foot_radius"].as<double>();
  const VectorXd q = base_pose({0, 0, height}, Quaterniond::Identity(),
                               Eigen::Map<const VectorXd>(joints.data(), 12));
  const auto out =
      eval_states(kRobots + name + ".urdf --robot " + kRobots + name + ".yaml", {state_line(q)});
  const auto& frames = out[0]["frames"];
  std::vector<std::string> yaml_joints;
  for (const auto& leg : yaml["legs"]) {
    const Vector3d foot = vec(frames[leg["foot_frame"].as<std::string>()]);
    const Vector3d hip = vec(frames[leg["joints"][1].as<std::string>()]);  // the hip (pitch) joint
    EXPECT_NEAR(foot.x(), hip.x(), 1e-5) << leg["name"];
    EXPECT_NEAR(foot.z(), radius, 1e-5) << leg["name"];
    for (const auto& j : leg["joints"]) yaml_joints.push_back(j.as<std::string>());
  }
  // With the YAML, q's joint order is the YAML leg order.
  EXPECT_EQ(out[0]["joints"].get<std::vector<std::string>>(), yaml_joints);
}

TEST_P(ShippedRobot, SummaryNamesMassDofAndJoints) {
  const std::string name = GetParam().name;
  const auto result =
      run_mato("model " + kRobots + name + ".urdf --robot " + kRobots + name + ".yaml");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_THAT(result.out, ::testing::HasSubstr("DoF        18 = 6 base + 12 joints"));
  std::ostringstream mass_line;
  mass_line << "mass       " << GetParam().mass << " kg";
  EXPECT_THAT(result.out, ::testing::HasSubstr(mass_line.str()));
  EXPECT_THAT(result.out, ::testing::HasSubstr("_foot"));
}

INSTANTIATE_TEST_SUITE_P(Robots, ShippedRobot,
                         ::testing::Values(Robot{"mini_cheetah", 8.912}, Robot{"a1", 12.453}),
                         [](const auto& test_info) { return test_info.param.name; });

// ------------------------------------------------------------------------------------------
// Input errors and help.

TEST(ModelCommand, MalformedLinesAreReportedWithLineNumbersAndSkipped) {
  const VectorXd q = base_pose({0, 0, 0.3}, Quaterniond::Identity(), VectorXd::Zero(12));
  const std::string input = state_line(q) +
                            R"({"q": [1, 2]})"
                            "\n"
                            "not json\n"
                            "\n" +
                            R"({"q": [0,0,0, 0,0,0,2, 0,0,0,0,0,0,0,0,0,0,0,0]})"
                            "\n" +
                            R"({"q": [0,0,0, 0,0,0,1, 0,0,0,0,0,0,0,0,0,0,0,0], "qd": []})"
                            "\n" +
                            state_line(q);
  const auto result = run_mato("model " + kRobots + "mini_cheetah.urdf --eval", input);
  EXPECT_EQ(result.status, 1);
  EXPECT_THAT(result.err, ::testing::HasSubstr("stdin line 2: \"q\" has 2 entries, expected 19"));
  EXPECT_THAT(result.err, ::testing::HasSubstr("stdin line 3: not valid JSON"));
  EXPECT_THAT(result.err, ::testing::HasSubstr("stdin line 5: "));
  EXPECT_THAT(result.err, ::testing::HasSubstr("quaternion"));
  EXPECT_THAT(result.err, ::testing::HasSubstr("stdin line 6: unknown key \"qd\""));
  const auto lines = result.out_lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(json::parse(lines[0])["line"], 1);
  EXPECT_EQ(json::parse(lines[1])["line"], 7);
}

TEST(ModelCommand, MissingFileFailsWithoutOutput) {
  const auto result = run_mato("model /nonexistent/robot.urdf");
  EXPECT_NE(result.status, 0);
  EXPECT_TRUE(result.out.empty());
}

TEST(ModelCommand, NonFiniteGravityIsRefusedNamingTheOption) {
  for (const char* g : {"nan 0 0", "0 inf -9.81", "0 0 -inf"}) {
    const auto result = run_mato("model " + kRobots + "mini_cheetah.urdf --gravity " + g);
    EXPECT_NE(result.status, 0) << g;
    EXPECT_TRUE(result.out.empty()) << g << ": " << result.out;
    EXPECT_THAT(result.err, ::testing::HasSubstr("--gravity")) << g;
  }
}

TEST(ModelCommand, HelpStatesTheStateConvention) {
  const auto result = run_mato("model --help");
  EXPECT_EQ(result.status, 0);
  EXPECT_THAT(result.out,
              ::testing::HasSubstr("q = [p (3, world), base quaternion x y z w (4), joints (n)]"));
  EXPECT_THAT(result.out,
              ::testing::HasSubstr(
                  "v = [base linear velocity (3, world), base angular velocity (3, world)"));
}

}  // namespace
