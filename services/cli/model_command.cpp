// `mato model URDF [--robot YAML] [--eval] [--gravity GX GY GZ]`: what the model library makes
// of a robot description (summary), or its dynamics at states read from stdin (--eval).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <spdlog/fmt/fmt.h>

#include "command.hpp"
#include "command_line.hpp"
#include "mato/core/error.hpp"
#include "mato/model/algorithms.hpp"
#include "mato/model/urdf_loader.hpp"
#include "model_eval.hpp"

namespace mato::cli {
namespace {

constexpr const char* kDescription =
    R"(Loads a floating-base URDF tree (the root link becomes the floating base; links behind
fixed joints are merged into their moving body and stay frames) and prints a summary: total
mass, degrees of freedom, joint order, limits, frames. --robot adds the robot YAML (leg joint
order, operating limits, armature).

Conventions (SI units, world z up):
  q = [p (3, world), base quaternion x y z w (4), joints (n)]        nq = n + 7
  v = [base linear velocity (3, world), base angular velocity (3, world), joint rates (n)]
  a = dv/dt                                                         nv = n + 6
  Generalised forces (tau) are dual to v: world force and moment about the base origin on the
  base, then joint torques. h = A(q) v = [linear; angular] momentum about the CoM (eq. 2).

--eval reads one JSON object per stdin line, {"q": [...], "v": [...], "a": [...]} (v and a may
be omitted: zero; blank lines are skipped), and writes one JSON line per input with keys
line, joints (names in q order), gravity, mass, M, tau (inverse dynamics, no contacts), A, h,
com and frames (world position of every link and frame by name). A malformed line is reported
on stderr with its line number and skipped; the exit status is then 1 after all lines are
processed (0 if every line was good, 2 if the model cannot be loaded).)";

class ModelCommand final : public Command {
 public:
  std::string name() const override { return "model"; }
  std::string summary() const override {
    return "summarise a URDF (+ robot YAML), or evaluate its dynamics on JSON states (--eval)";
  }

  void configure(CLI::App& app) override {
    app.footer(kDescription);
    app.add_option("urdf", urdf_path_, "robot description (URDF)")
        ->required()
        ->check(CLI::ExistingFile);
    app.add_option("--robot", yaml_path_, "robot YAML (deploy/robots/<robot>.yaml)")
        ->check(CLI::ExistingFile);
    app.add_flag("--eval", eval_, "read JSON states from stdin, write JSON results to stdout");
    // Each component within the motion spec's bound on gravity's magnitude (docs/motion.md).
    app.add_option("--gravity", gravity_, "gravity vector (world), default 0 0 -9.81")
        ->expected(3)
        ->check(service::number_in(-100.0, 100.0, "m/s^2"));
  }

  int run() override {
    load();
    return eval_ ? run_eval() : print_summary();
  }

 private:
  void load() {
    if (yaml_path_.empty()) {
      model_ = model::build_model(urdf_path_);
    } else {
      config_ = model::load_robot_config(yaml_path_);
      namespace fs = std::filesystem;
      std::error_code ec;
      if (!fs::equivalent(config_->urdf_path, urdf_path_, ec)) {
        std::fprintf(stderr, "mato model: note: %s names %s; using %s as given\n",
                     yaml_path_.c_str(), config_->urdf_path.c_str(), urdf_path_.c_str());
      }
      model_ = model::build_model(urdf_path_, *config_);
    }
    if (!gravity_.empty()) {
      const Vec3 g(gravity_[0], gravity_[1], gravity_[2]);
      ensure(g.allFinite(), "--gravity {} {} {}: every component must be a finite number", g.x(),
             g.y(), g.z());
      model_.gravity = g;
    }
  }

  int run_eval() {
    model::Data data(model_);
    std::string line;
    int line_number = 0;
    int failures = 0;
    while (std::getline(std::cin, line)) {
      ++line_number;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      try {
        nlohmann::json out = evaluate(model_, data, parse_state(model_, line));
        out["line"] = line_number;
        std::cout << out.dump() << '\n';
      } catch (const std::exception& e) {
        ++failures;
        std::cout.flush();
        std::fprintf(stderr, "mato model: stdin line %d: %s\n", line_number, e.what());
      }
    }
    std::cout.flush();
    return failures == 0 ? 0 : 1;
  }

  int print_summary() const {
    const model::Model& m = model_;
    model::Data data(m);
    const VecX q0 = model::neutral(m);
    const Vec3& com0 = model::center_of_mass(m, data, q0);
    std::string out;
    out += fmt::format("model      {} ({}{})\n", m.name, urdf_path_,
                       config_ ? ", robot " + yaml_path_ : std::string());
    out += fmt::format("base       {} (floating)\n", m.body_names[0]);
    out += fmt::format("mass       {:.6g} kg\n", model::total_mass(m));
    out += fmt::format("DoF        {} = 6 base + {} joints (nq {}, nv {})\n", m.nv, m.num_joints(),
                       m.nq, m.nv);
    out +=
        fmt::format("gravity    [{:g}, {:g}, {:g}]\n", m.gravity.x(), m.gravity.y(), m.gravity.z());
    out += fmt::format("com at q0  [{:.6g}, {:.6g}, {:.6g}] (base frame, zero joints)\n", com0.x(),
                       com0.y(), com0.z());
    out +=
        "q = [p (3), quaternion x y z w (4), joints]; v = [world linear (3), world angular (3), joints]\n\n";
    out += fmt::format("{:>3} {:>3}  {:<20} {:<11} {:<22} {:>9} {:>9} {:>9} {:>8} {:>9}\n", "iq",
                       "iv", "joint", "type", "axis (child frame)", "lower", "upper", "velocity",
                       "effort", "armature");
    for (int i = 1; i < m.nbodies; ++i) {
      const int iq = m.idx_q[i], iv = m.idx_v[i];
      const Vec3& axis = m.joint_axes[i];
      out += fmt::format(
          "{:>3} {:>3}  {:<20} {:<11} {:<22} {:>9.4g} {:>9.4g} {:>9.4g} {:>8.4g} {:>9.4g}\n", iq,
          iv, m.joint_names[i], joint_type_name(m.joint_types[i]),
          fmt::format("[{:g}, {:g}, {:g}]", axis.x() + 0.0, axis.y() + 0.0, axis.z() + 0.0),
          m.lower_position_limit[iq], m.upper_position_limit[iq], m.velocity_limit[iv],
          m.effort_limit[iv], m.armature[iv]);
    }
    out += fmt::format("\n{:<26} {:<12} {:<20} {}\n", "frame", "type", "on body",
                       "position at q0 (world)");
    model::forward_kinematics(m, data, q0);
    model::update_frame_placements(m, data);
    for (std::size_t i = 0; i < m.frames.size(); ++i) {
      const auto& f = m.frames[i];
      const Vec3& p = data.oMf[i].translation;
      out += fmt::format("{:<26} {:<12} {:<20} [{:.6g}, {:.6g}, {:.6g}]\n", f.name,
                         frame_type_name(f.type), m.body_names[static_cast<std::size_t>(f.body)],
                         p.x(), p.y(), p.z());
    }
    if (config_) out += robot_summary(*config_);
    std::fputs(out.c_str(), stdout);
    return 0;
  }

  static std::string robot_summary(const model::RobotConfig& c) {
    std::string out =
        fmt::format("\nrobot      {}: foot radius {:g} m, standing base height {:g} m\n", c.robot,
                    c.foot_radius, c.standing_base_height);
    for (int l = 0; l < kNumLegs; ++l) {
      const auto& leg = c.legs[static_cast<std::size_t>(l)];
      out += fmt::format(
          "leg {}     {:<3} joints {}, {}, {}; foot {}; standing [{:g}, {:g}, {:g}]\n", l, leg.name,
          leg.joints[0], leg.joints[1], leg.joints[2], leg.foot_frame, c.standing_joints[3 * l],
          c.standing_joints[3 * l + 1], c.standing_joints[3 * l + 2]);
    }
    out += fmt::format("pd gains   kp [{:g}, {:g}, {:g}], kd [{:g}, {:g}, {:g}]\n", c.kp[0],
                       c.kp[1], c.kp[2], c.kd[0], c.kd[1], c.kd[2]);
    out += fmt::format("spine      {}\n", c.spine ? "sign/offset table present" : "none");
    return out;
  }

  static const char* joint_type_name(model::JointType type) {
    switch (type) {
      case model::JointType::FreeFlyer: return "free-flyer";
      case model::JointType::Revolute: return "revolute";
      case model::JointType::Continuous: return "continuous";
      case model::JointType::Prismatic: return "prismatic";
    }
    return "?";
  }

  static const char* frame_type_name(model::FrameType type) {
    switch (type) {
      case model::FrameType::Link: return "link";
      case model::FrameType::FixedJoint: return "fixed joint";
      case model::FrameType::Joint: return "joint";
    }
    return "?";
  }

  std::string urdf_path_;
  std::string yaml_path_;
  bool eval_ = false;
  std::vector<double> gravity_;
  model::Model model_;
  std::optional<model::RobotConfig> config_;
};

}  // namespace

std::unique_ptr<Command> make_model_command() { return std::make_unique<ModelCommand>(); }

}  // namespace mato::cli
