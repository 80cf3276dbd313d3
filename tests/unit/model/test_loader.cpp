// URDF + YAML loading: structure, joint order, merged fixed links, limits, and the errors for
// bad input (each asserted on its message).
#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace mato::model::test {
namespace {

std::string inertial(double mass, const std::string& moments) {
  return "<inertial><mass value=\"" + std::to_string(mass) + "\"/><inertia " + moments +
         "/></inertial>";
}
const std::string kGoodMoments =
    "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.025\"";

std::string link(const std::string& name, const std::string& inner = inertial(1.0, kGoodMoments)) {
  return "<link name=\"" + name + "\">" + inner + "</link>";
}
std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><axis xyz=\"0 1 0\"/>" +
         "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"10\"/></joint>";
}
std::string robot(const std::string& body) { return "<robot name=\"bad\">" + body + "</robot>"; }

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// The shipped Mini Cheetah config, edited, parsed from a string (its URDF path still resolves).
RobotConfig edited_config(const std::string& from, const std::string& to) {
  const std::string text = replaced(read(deploy_path("robots/mini_cheetah.yaml")), from, to);
  RobotConfig config =
      parse_robot_config(YamlNode::load_string(text, "edited.yaml"), deploy_path("robots"));
  config.yaml_path = "edited.yaml";
  return config;
}

TEST(Loader, MiniCheetahStructure) {
  const Robot& robot = mini_cheetah();
  const Model& model = robot.model;
  EXPECT_EQ(model.nq, 19);
  EXPECT_EQ(model.nv, 18);
  EXPECT_EQ(model.nbodies, 13);
  EXPECT_EQ(model.body_names[0], "trunk");
  // robots.md masses: trunk 3.3, per leg abad 0.54 + thigh 0.634 + shank 0.064 + 3 rotors 0.055.
  EXPECT_NEAR(total_mass(model), 3.3 + 4 * (0.54 + 0.634 + 0.064 + 3 * 0.055), 1e-12);
  // The two abad rotors of each side are fixed to the trunk: merged into its body.
  EXPECT_NEAR(model.inertias[0].mass, 3.3 + 4 * 0.055, 1e-12);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_EQ(model.frames[robot.foot_frames[leg]].name, robot.config.legs[leg].foot_frame);
  }
}

TEST(Loader, JointOrderFollowsTheYamlNotTheNames) {
  const Robot& robot = mini_cheetah();
  const std::vector<std::string> order = robot.config.joint_order();
  ASSERT_EQ(order.front(), "FR_abad");  // alphabetical order would start with FL_abad
  for (int k = 0; k < kNumJoints; ++k) EXPECT_EQ(robot.model.joint_names[k + 1], order[k]);
  EXPECT_EQ(robot.model.idx_v[1], 6);
  EXPECT_EQ(robot.model.idx_q[1], 7);
}

TEST(Loader, ReorderedYamlReordersTheJoints) {
  // Swap legs FR and HL in the YAML; q[7..9] must then move the HL foot.
  const RobotConfig config = edited_config(
      "  - name: FR\n    joints: [FR_abad, FR_hip, FR_knee]\n    foot_frame: FR_foot\n"
      "  - name: FL\n    joints: [FL_abad, FL_hip, FL_knee]\n    foot_frame: FL_foot\n"
      "  - name: HR\n    joints: [HR_abad, HR_hip, HR_knee]\n    foot_frame: HR_foot\n"
      "  - name: HL\n    joints: [HL_abad, HL_hip, HL_knee]\n    foot_frame: HL_foot",
      "  - name: HL\n    joints: [HL_abad, HL_hip, HL_knee]\n    foot_frame: HL_foot\n"
      "  - name: FL\n    joints: [FL_abad, FL_hip, FL_knee]\n    foot_frame: FL_foot\n"
      "  - name: HR\n    joints: [HR_abad, HR_hip, HR_knee]\n    foot_frame: HR_foot\n"
      "  - name: FR\n    joints: [FR_abad, FR_hip, FR_knee]\n    foot_frame: FR_foot");
  const Model model = build_model(config.urdf_path, config);
  EXPECT_EQ(model.joint_names[1], "HL_abad");
  EXPECT_EQ(model.joint_names[12], "FR_knee");
  Data data(model);
  VecX q = neutral(model);
  forward_kinematics(model, data, q);
  const Vec3 hl0 = frame_placement(model, data, model.frame_index("HL_foot")).translation;
  const Vec3 fr0 = frame_placement(model, data, model.frame_index("FR_foot")).translation;
  q[8] = 0.3;  // second joint: HL_hip
  forward_kinematics(model, data, q);
  EXPECT_GT((frame_placement(model, data, model.frame_index("HL_foot")).translation - hl0).norm(),
            0.05);
  EXPECT_EQ(frame_placement(model, data, model.frame_index("FR_foot")).translation, fr0);
}

TEST(Loader, UrdfOnlyOrderIsDepthFirstInDocumentOrder) {
  const Model& model = tree();
  const std::vector<std::string> expected = {"root_joint", "zeta", "alpha", "beta", "gamma"};
  EXPECT_EQ(model.joint_names, expected);
  EXPECT_EQ(model.parents, (std::vector<int>{-1, 0, 1, 0, 3}));
  EXPECT_EQ(model.joint_types[2], JointType::Continuous);
  EXPECT_EQ(model.joint_types[3], JointType::Prismatic);
  EXPECT_EQ(model.axis_kinds[1], AxisKind::General);
  EXPECT_EQ(model.axis_kinds[3], AxisKind::Z);
  EXPECT_EQ(model.axis_signs[3], -1.0);
  EXPECT_TRUE(std::isinf(model.upper_position_limit[model.idx_q[2]]));
  EXPECT_EQ(model.upper_position_limit[model.idx_q[4]], 1.5);
  // The fixed "tip" (0.1 kg) is merged into arm2 (0.3 kg); the marker is a massless frame.
  EXPECT_NEAR(model.inertias[2].mass, 0.4, 1e-15);
  EXPECT_NEAR(total_mass(model), 2.0 + 0.5 + 0.3 + 0.1 + 0.4 + 0.2, 1e-14);
  for (const char* name :
       {"base", "arm1", "arm2", "tip", "arm2_tip_fixed", "marker", "marker_fixed", "gamma"}) {
    EXPECT_TRUE(model.has_frame(name)) << name;
  }
}

TEST(Loader, MergedLinkFramesKeepTheirPlacement) {
  // FR_abad_rotor is fixed to the trunk at (0.125, -0.049, 0) (robots.md).
  const Model& model = mini_cheetah().model;
  const Frame& rotor = model.frames[model.frame_index("FR_abad_rotor")];
  EXPECT_EQ(rotor.body, 0);
  EXPECT_LT((rotor.placement.translation - Vec3(0.125, -0.049, 0.0)).norm(), 1e-15);
  EXPECT_EQ(rotor.type, FrameType::Link);
}

TEST(Loader, ArmatureIsOnTheMassMatrixDiagonal) {
  const Robot& robot = mini_cheetah();
  const Model plain = build_model(robot.config.urdf_path);  // no YAML: no armature
  std::mt19937 rng(80);
  const VecX q = random_configuration(robot.model, rng);
  Data a(robot.model), b(plain);
  // The URDF's document order is the YAML's (FR, FL, HR, HL), so the two models align.
  ASSERT_EQ(plain.joint_names, robot.model.joint_names);
  MatX diff = crba(robot.model, a, q) - crba(plain, b, q);
  for (int k = 0; k < kNumJoints; ++k) {
    EXPECT_NEAR(diff(6 + k, 6 + k), robot.config.armature[k % 3], 1e-15);
  }
  diff.diagonal().setZero();
  EXPECT_EQ(diff.norm(), 0.0);
}

TEST(Loader, LimitsComeFromTheYaml) {
  const Robot& robot = mini_cheetah();
  for (int leg = 0; leg < 4; ++leg) {
    for (int k = 0; k < 3; ++k) {
      const int iq = 7 + 3 * leg + k, iv = 6 + 3 * leg + k;
      EXPECT_EQ(robot.model.lower_position_limit[iq], robot.config.joint_limits[k].lower);
      EXPECT_EQ(robot.model.upper_position_limit[iq], robot.config.joint_limits[k].upper);
      EXPECT_EQ(robot.model.velocity_limit[iv], robot.config.joint_limits[k].velocity);
      EXPECT_EQ(robot.model.effort_limit[iv], robot.config.joint_limits[k].effort);
    }
  }
}

TEST(Loader, TorqueSpeedLineOfTheMiniCheetahFromItsMotorData) {
  // robots.md: KT 0.05 N m/A, R 0.173 ohm, 24 V, gears 6 / 6 / 9.33 -> no-load V / (KT G),
  // stall G KT V / R (rounded to 0.1 in the YAML).
  const std::array<double, 3> gear = {6.0, 6.0, 9.33};
  for (int k = 0; k < 3; ++k) {
    const JointLimitConfig& limit = mini_cheetah().config.joint_limits[k];
    ASSERT_TRUE(limit.torque_speed.has_value()) << k;
    EXPECT_NEAR(limit.torque_speed->no_load_speed, 24.0 / (0.05 * gear[k]), 0.05) << k;
    EXPECT_NEAR(limit.torque_speed->stall_torque, gear[k] * 0.05 * 24.0 / 0.173, 0.05) << k;
  }
  // Knee: the effort clamp (26 N m) below 30.7 rad/s, the line above, zero at and past no-load.
  const JointLimitConfig& knee = mini_cheetah().config.joint_limits[2];
  EXPECT_EQ(knee.max_torque(0.0), 26.0);
  EXPECT_EQ(knee.max_torque(-20.0), 26.0);
  EXPECT_NEAR(knee.max_torque(40.0), 64.7 * (1.0 - 40.0 / 51.4), 1e-12);
  EXPECT_NEAR(knee.max_torque(-40.0), 64.7 * (1.0 - 40.0 / 51.4), 1e-12);
  EXPECT_EQ(knee.max_torque(60.0), 0.0);
}

TEST(Loader, A1HasNoTorqueSpeedLine) {
  for (int k = 0; k < 3; ++k) {
    const JointLimitConfig& limit = a1().config.joint_limits[k];
    EXPECT_FALSE(limit.torque_speed.has_value()) << k;
    EXPECT_EQ(limit.max_torque(25.0), limit.effort) << k;
  }
}

// ---- bad URDFs ------------------------------------------------------------------------------

TEST(LoaderErrors, LinkWithTwoParentsIsNotATree) {
  const std::string xml =
      robot(link("a") + link("b") + link("c") + joint("j1", "revolute", "a", "c") +
            joint("j2", "revolute", "b", "c") + joint("j3", "revolute", "a", "b"));
  const std::string msg = message_of([&] { build_model_from_string(xml, "loop.urdf"); });
  EXPECT_NE(msg.find("loop.urdf"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a tree"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'c' has two parent joints"), std::string::npos) << msg;
}

TEST(LoaderErrors, TwoRootsIsNotASingleTree) {
  const std::string xml =
      robot(link("a") + link("b") + link("c") + joint("j1", "revolute", "a", "c"));
  const std::string msg = message_of([&] { build_model_from_string(xml, "forest.urdf"); });
  EXPECT_NE(msg.find("not a single tree"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'a', 'b'"), std::string::npos) << msg;
}

TEST(LoaderErrors, NonPositiveMass) {
  const std::string xml =
      robot(link("a") + link("b", inertial(0.0, kGoodMoments)) + joint("j", "revolute", "a", "b"));
  const std::string msg = message_of([&] { build_model_from_string(xml, "m.urdf"); });
  EXPECT_NE(msg.find("link 'b'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("mass 0 must be positive"), std::string::npos) << msg;
}

TEST(LoaderErrors, InertiaNotPositiveDefinite) {
  const std::string moments =
      "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"-0.001\"";
  const std::string xml =
      robot(link("a") + link("b", inertial(1.0, moments)) + joint("j", "revolute", "a", "b"));
  const std::string msg = message_of([&] { build_model_from_string(xml, "pd.urdf"); });
  EXPECT_NE(msg.find("link 'b'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not positive definite"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-0.001"), std::string::npos) << msg;
}

TEST(LoaderErrors, TriangleInequalityOfThePublishedThigh) {
  // robots.md: the published Mini Cheetah thigh inertia, principal moments about
  // 408 + 1791 < 2295 (e-6 kg m^2).
  const std::string moments =
      "ixx=\"0.001983\" ixy=\"0.000245\" ixz=\"0.000013\" iyy=\"0.002103\" iyz=\"0.0000015\" izz=\"0.000408\"";
  const std::string xml = robot(link("trunk") + link("thigh", inertial(0.634, moments)) +
                                joint("hip", "revolute", "trunk", "thigh"));
  const std::string msg = message_of([&] { build_model_from_string(xml, "thigh.urdf"); });
  EXPECT_NE(msg.find("link 'thigh'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("triangle inequality"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.00229"), std::string::npos) << msg;  // the largest moment is named
}

TEST(LoaderErrors, UnsupportedJointType) {
  const std::string xml = robot(link("a") + link("b") + joint("free", "floating", "a", "b"));
  const std::string msg = message_of([&] { build_model_from_string(xml, "f.urdf"); });
  EXPECT_NE(msg.find("joint 'free'"), std::string::npos) << msg;
}

TEST(LoaderErrors, MasslessMovingSubtree) {
  const std::string xml = robot(link("a") + link("b", "") + joint("j", "revolute", "a", "b"));
  const std::string msg = message_of([&] { build_model_from_string(xml, "z.urdf"); });
  EXPECT_NE(msg.find("joint 'j' moves only massless links"), std::string::npos) << msg;
}

// ---- bad YAML against a good URDF -----------------------------------------------------------

TEST(LoaderErrors, YamlJointMissingFromUrdf) {
  const RobotConfig config =
      edited_config("[FL_abad, FL_hip, FL_knee]", "[FL_abad, FL_hip, FL_kne]");
  const std::string msg = message_of([&] { build_model(config.urdf_path, config); });
  EXPECT_NE(msg.find("edited.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("legs[1].joints[2] = 'FL_kne' is not a joint"), std::string::npos) << msg;
}

TEST(LoaderErrors, YamlFootFrameMissingFromUrdf) {
  const RobotConfig config = edited_config("foot_frame: HR_foot", "foot_frame: HR_toe");
  const std::string msg = message_of([&] { build_model(config.urdf_path, config); });
  EXPECT_NE(msg.find("legs[2].foot_frame = 'HR_toe'"), std::string::npos) << msg;
}

TEST(LoaderErrors, YamlLimitsOutsideUrdfLimits) {
  const RobotConfig config =
      edited_config("knee: {lower: -0.2, upper: 2.7", "knee: {lower: -0.2, upper: 3.5");
  const std::string msg = message_of([&] { build_model(config.urdf_path, config); });
  EXPECT_NE(msg.find("joint_limits.knee.upper = 3.5 lies outside the URDF limit"),
            std::string::npos)
      << msg;
}

TEST(LoaderErrors, YamlBaseLinkMustBeTheRoot) {
  const RobotConfig config = edited_config("base_link: trunk", "base_link: FR_abad");
  const std::string msg = message_of([&] { build_model(config.urdf_path, config); });
  EXPECT_NE(msg.find("base_link 'FR_abad' is not the root link"), std::string::npos) << msg;
}

TEST(LoaderErrors, YamlUnknownKey) {
  const std::string msg = message_of([&] { edited_config("foot_radius:", "foot_radus:"); });
  EXPECT_NE(msg.find("unknown field 'foot_radus'"), std::string::npos) << msg;
}

TEST(LoaderErrors, TorqueSpeedLineMustBePositiveAndFinite) {
  std::string msg = message_of([&] { edited_config("stall_torque: 64.7", "stall_torque: 0.0"); });
  EXPECT_NE(msg.find("edited.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("joint_limits.knee.stall_torque: must be positive, got 0"), std::string::npos)
      << msg;
  msg = message_of([&] { edited_config("no_load_speed: 51.4", "no_load_speed: -51.4"); });
  EXPECT_NE(msg.find("joint_limits.knee.no_load_speed: must be positive, got -51.4"),
            std::string::npos)
      << msg;
  msg = message_of([&] { edited_config("no_load_speed: 51.4", "no_load_speed: .inf"); });
  EXPECT_NE(msg.find("joint_limits.knee.no_load_speed: expected a finite number"),
            std::string::npos)
      << msg;
  msg = message_of([&] { edited_config("stall_torque: 64.7", "stall_torque: .nan"); });
  EXPECT_NE(msg.find("joint_limits.knee.stall_torque: expected a finite number"), std::string::npos)
      << msg;
}

TEST(LoaderErrors, TorqueSpeedLineNeedsBothEnds) {
  const std::string msg = message_of(
      [&] { edited_config(", stall_torque: 64.7, no_load_speed: 51.4", ", stall_torque: 64.7"); });
  EXPECT_NE(
      msg.find(
          "joint_limits.knee: stall_torque and no_load_speed go together: 'no_load_speed' is missing"),
      std::string::npos)
      << msg;
}

TEST(LoaderErrors, YamlOmittingAMovableJoint) {
  // A URDF with a fifth movable joint that the YAML does not list.
  std::string xml = read(mini_cheetah().config.urdf_path);
  xml = replaced(xml, "</robot>",
                 link("tail") + joint("tail_joint", "revolute", "trunk", "tail") + "</robot>");
  const RobotConfig& config = mini_cheetah().config;
  const std::string msg = message_of([&] { build_model_from_string(xml, "tailed.urdf", config); });
  EXPECT_NE(msg.find("movable joint 'tail_joint' is not listed"), std::string::npos) << msg;
}

}  // namespace
}  // namespace mato::model::test
