// consensus_table_one: Table I of the paper reproduced. For each motion, the hierarchical plan
// (one CEN-WBD iteration) and the alternating one (3 iterations): CEN / WBD solve times and the
// CoM / EE / AM consensus residuals, side by side with the paper's values. Prints a Markdown
// table; --json <file> also writes every run (per-iteration records included). --weights picks
// the whole-body tracking weights (consensus::WeightPolicy: tuned, the specs' own, or paper, one
// set for every plan; both: a table for each), --wbd-only adds Fig. 4's WBD-only plan.
//
//   consensus_table_one [--motions twisting_jump,canter] [--iterations 3] [--threads 2]
//                       [--weights tuned|paper|both] [--json table_one.json] [--dump dir]
//                       [--srbm-ik] [--wbd-only]
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "mato/centroidal/ordering.hpp"
#include "mato/consensus/consensus.hpp"
#include "mato/core/error.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/motion/trajectory_json.hpp"

namespace {

using namespace mato;

// Table I of the paper: times CEN, WBD (s); residuals CoM (m), EE (m), AM (kg m^2/s).
struct PaperRow {
  const char* label;
  double alt_cen, alt_wbd, hier_cen, hier_wbd;
  motion::ConsensusResiduals alt, hier;
};
const std::map<std::string, PaperRow> kPaper = {
    {"canter", {"Cantering", 36.8, 4.9, 14.0, 3.4, {1.3, 6.9, 9.9}, {1.4, 8.3, 12.7}}},
    {"parkour", {"\"Parkour\"", 213.0, 10.3, 53.8, 7.4, {5.2, 11.3, 42.9}, {53.8, 49.7, 197.2}}},
    {"zero_g_reorientation",
     {"Inertia shaping", 35.9, 48.1, 4.1, 45.8, {0, 12.9, 0}, {0, 290.0, 0}}},
    {"twisting_jump", {"Twisting jump", 45.3, 5.3, 2.5, 2.4, {0.7, 1.5, 6.2}, {4.15, 22.1, 47.1}}},
};

// The CEN settings each motion is tuned with (tests/unit/centroidal: the parkour needs a larger
// foot box and normal-force limit than the defaults); generous time limits for the long solves.
consensus::ConsensusOptions options_for(const std::string& motion) {
  consensus::ConsensusOptions o;
  o.centroidal.solver.max_cpu_time = 600.0;
  o.centroidal.solver.max_wall_time = 900.0;
  o.centroidal.solver.max_iterations = 3000;
  if (motion.rfind("parkour", 0) == 0) {
    o.centroidal.constraints.box_half_extent = Vec3(0.225, 0.10, 0.15);
    o.centroidal.constraints.max_normal_force_factor = 3.0;
  }
  return o;
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

nlohmann::json to_json(const motion::ConsensusResiduals& r) {
  return {{"com", r.com}, {"ee", r.ee}, {"am", r.am}, {"orientation", r.orientation}};
}

// The inertia residual of the final iteration (consensus::inertia_residual), when both levels
// have a trajectory (not a WBD-only plan, which has no CEN solution).
std::optional<double> inertia_of(const consensus::PlanResult& p, const model::Robot& robot) {
  if (p.centroidal.knots.empty() || p.trajectory.empty()) return std::nullopt;
  return consensus::inertia_residual(p.centroidal, p.trajectory, robot);
}

nlohmann::json to_json(const consensus::PlanResult& p, const model::Robot& robot) {
  nlohmann::json iterations = nlohmann::json::array();
  for (const consensus::IterationRecord& r : p.iterations) {
    iterations.push_back({{"iteration", r.iteration},
                          {"cen_s", r.cen_s},
                          {"wbd_s", r.wbd_s},
                          {"residuals", to_json(r.residuals)},
                          {"cen_status", centroidal::to_string(r.cen_status)},
                          {"cen_iterations", r.cen_solver_iterations},
                          {"wbd_status", r.wbd_ran ? ocp::to_string(r.wbd_status) : "not run"},
                          {"wbd_iterations", r.wbd_solver_iterations}});
  }
  // Fig. 6 material: the ellipsoid semi-axes of the final CEN solution and the whole-body l_z.
  nlohmann::json semi_axes = nlohmann::json::array(), time = nlohmann::json::array(),
                 lz = nlohmann::json::array();
  for (const Vec3& e : p.semi_axes) semi_axes.push_back({e.x(), e.y(), e.z()});
  for (const motion::TrajectoryKnot& k : p.trajectory.knots) {
    time.push_back(k.time);
    lz.push_back(k.h[5]);
  }
  nlohmann::json final_yaw_deg = nullptr;
  if (!p.trajectory.empty()) {
    const Mat3 r = p.trajectory.knots.back().orientation().toRotationMatrix();
    final_yaw_deg = std::atan2(r(1, 0), r(0, 0)) * 180.0 / std::numbers::pi;
  }
  return {{"planner", consensus::to_string(p.planner)},
          {"final_yaw_deg", final_yaw_deg},
          {"semi_axes", semi_axes},
          {"time", time},
          {"angular_momentum_z", lz},
          {"status", consensus::to_string(p.status)},
          {"reason", p.reason},
          {"ellipsoid", p.ellipsoid},
          {"cen_s", p.cen_seconds()},
          {"wbd_s", p.wbd_seconds()},
          {"residuals", to_json(p.final_residuals())},
          {"inertia_residual",
           inertia_of(p, robot) ? nlohmann::json(*inertia_of(p, robot)) : nlohmann::json(nullptr)},
          {"iterations", iterations}};
}

std::string cell(double a, double b, int precision) {
  return fmt::format("{:.{}f}, {:.{}f}", a, precision, b, precision);
}
std::string cell(const motion::ConsensusResiduals& r, std::optional<double> inertia) {
  return fmt::format("{:.3f}, {:.3f}, {:.3f}, {:.3f}, {}", r.com, r.ee, r.am, r.orientation,
                     inertia ? fmt::format("{:.3f}", *inertia) : "-");
}
std::string paper_cell(const motion::ConsensusResiduals& r) {
  return fmt::format("{:.2f}, {:.2f}, {:.2f}, -, -", r.com, r.ee, r.am);
}
// Per residual, whether the alternating run ends below the hierarchical one (the paper's claim);
// "=" when both are round-off (below consensus::kNegligibleResidual).
std::string lowered(const motion::ConsensusResiduals& hier, const motion::ConsensusResiduals& alt,
                    std::optional<double> hier_inertia = std::nullopt,
                    std::optional<double> alt_inertia = std::nullopt) {
  const auto one = [](const char* name, double h, double a) {
    if (std::max(h, a) < consensus::kNegligibleResidual) return fmt::format("{} =", name);
    return fmt::format("{} {}", name, a < h ? "yes" : "NO");
  };
  std::string out = one("CoM", hier.com, alt.com) + ", " + one("EE", hier.ee, alt.ee) + ", " +
                    one("AM", hier.am, alt.am) + ", " +
                    one("rot", hier.orientation, alt.orientation);
  if (hier_inertia && alt_inertia) out += ", " + one("I", *hier_inertia, *alt_inertia);
  return out;
}

struct Args;
void dump(const Args& args, const std::string& stem, const consensus::PlanResult& p);

struct Args {
  std::vector<std::string> motions{"twisting_jump", "zero_g_reorientation", "canter", "parkour"};
  int iterations = 3;
  int threads = 2;
  std::string json;
  std::string dump;  // directory for the final trajectories, <motion>_<run>_{wbd,cen}.json
  bool srbm_ik = false;
  bool wbd_only = false;
  std::vector<consensus::WeightPolicy> weights{consensus::WeightPolicy::Tuned};
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      ensure(i + 1 < argc, "{} needs a value", arg);
      return argv[++i];
    };
    if (arg == "--motions") a.motions = split(value());
    else if (arg == "--iterations") a.iterations = std::stoi(value());
    else if (arg == "--threads") a.threads = std::stoi(value());
    else if (arg == "--json") a.json = value();
    else if (arg == "--dump") a.dump = value();
    else if (arg == "--srbm-ik") a.srbm_ik = true;
    else if (arg == "--wbd-only") a.wbd_only = true;
    else if (arg == "--weights") {
      const std::string w = value();
      a.weights = w == "both"
                      ? std::vector{consensus::WeightPolicy::Tuned, consensus::WeightPolicy::Paper}
                      : std::vector{consensus::weight_policy_from_string(w)};
    } else
      fail(
          "unknown argument '{}' (--motions a,b --iterations n --threads n --weights "
          "tuned|paper|both --json file --dump dir --srbm-ik --wbd-only)",
          arg);
  }
  return a;
}

void dump(const Args& args, const std::string& stem, const consensus::PlanResult& p) {
  if (args.dump.empty()) return;
  if (!p.trajectory.empty())
    motion::save_trajectory(p.trajectory, args.dump + "/" + stem + "_wbd.json");
  if (!p.centroidal_trajectory.empty())
    motion::save_trajectory(p.centroidal_trajectory, args.dump + "/" + stem + "_cen.json");
}

}  // namespace

int main(int argc, char** argv) try {
  centroidal::run_scotch_on_one_thread();  // before the thread pool
  const Args args = parse(argc, argv);
  const std::string deploy = MATO_DEPLOY_DIR;
  ocp::ThreadPool pool(args.threads);
  nlohmann::json out = nlohmann::json::object();
  std::string table =
      "| Motion | weights | Solve times CEN, WBD (s) | Hierarchical | Residuals CoM, EE, AM, rot, I "
      "| Hierarchical | alternation lowers |\n"
      "| --- | --- | --- | --- | --- | --- | --- |\n";
  std::string extra;  // WBD-only and SRBM+IK rows
  for (const std::string& name : args.motions) {
    const motion::MotionSpec spec =
        motion::load_motion_spec(deploy + "/motions/" + name + ".yaml", deploy + "/robots");
    const model::Robot robot = model::load_robot(deploy + "/robots/" + spec.robot + ".yaml");
    const auto progress = [&](const consensus::Progress& p) {
      if (p.stage == consensus::Progress::Stage::Starting) return;
      const auto& r = p.record;
      std::fprintf(stderr, "  %s it %d/%d %s: cen %.2f s (%s)%s", name.c_str(), r.iteration,
                   p.max_iterations,
                   p.stage == consensus::Progress::Stage::Centroidal ? "CEN" : "WBD", r.cen_s,
                   centroidal::to_string(r.cen_status), r.wbd_ran ? "" : "\n");
      if (r.wbd_ran)
        std::fprintf(
            stderr, ", wbd %.2f s (%s, %d it), residuals %.3f %.3f %.3f %.3f, elapsed %.1f s\n",
            r.wbd_s, ocp::to_string(r.wbd_status), r.wbd_solver_iterations, r.residuals.com,
            r.residuals.ee, r.residuals.am, r.residuals.orientation, p.elapsed_s);
    };
    const auto it = kPaper.find(name);
    const std::string label = it != kPaper.end() ? it->second.label : name;
    const auto mark = [](const consensus::PlanResult& p) {
      return p.done() ? std::string() : " (failed)";
    };
    for (const consensus::WeightPolicy weights : args.weights) {
      const std::string policy = consensus::to_string(weights);
      std::map<std::string, consensus::PlanResult> runs;
      for (const auto& [key, iterations] :
           {std::pair{"hierarchical", 1}, std::pair{"alternating", args.iterations}}) {
        consensus::ConsensusOptions options = options_for(name);
        options.policy = iterations == 1 ? consensus::ConsensusPolicy::hierarchical()
                                         : consensus::ConsensusPolicy::fixed(iterations);
        options.weights = weights;
        std::fprintf(stderr, "%s, %s, %s weights:\n", name.c_str(), key, policy.c_str());
        runs[key] = consensus::plan(robot, spec, options, progress, nullptr, &pool);
        std::fprintf(stderr, "  -> %s %s\n", consensus::to_string(runs[key].status),
                     runs[key].reason.c_str());
        out[name][policy][key] = to_json(runs[key], robot);
        dump(args, name + "_" + policy + "_" + key, runs[key]);
      }
      const consensus::PlanResult& alt = runs["alternating"];
      const consensus::PlanResult& hier = runs["hierarchical"];
      table += fmt::format("| {} (mato) | {} | {}{} | {}{} | {} | {} | {} |\n", label, policy,
                           cell(alt.cen_seconds(), alt.wbd_seconds(), 1), mark(alt),
                           cell(hier.cen_seconds(), hier.wbd_seconds(), 1), mark(hier),
                           cell(alt.final_residuals(), inertia_of(alt, robot)),
                           cell(hier.final_residuals(), inertia_of(hier, robot)),
                           lowered(hier.final_residuals(), alt.final_residuals(),
                                   inertia_of(hier, robot), inertia_of(alt, robot)));
    }
    if (it != kPaper.end()) {
      const PaperRow& p = it->second;
      table += fmt::format("| {} (paper) | - | {} | {} | {} | {} | {} |\n", label,
                           cell(p.alt_cen, p.alt_wbd, 1), cell(p.hier_cen, p.hier_wbd, 1),
                           paper_cell(p.alt), paper_cell(p.hier),
                           lowered(p.hier, p.alt).substr(0, lowered(p.hier, p.alt).rfind(',')));
    }
    for (const auto& [key, planner, wanted] :
         {std::tuple{"srbm_ik", consensus::PlannerKind::SrbmIk, args.srbm_ik},
          std::tuple{"wbd_only", consensus::PlannerKind::WbdOnly, args.wbd_only}}) {
      if (!wanted) continue;
      consensus::ConsensusOptions options = options_for(name);
      options.planner = planner;
      options.weights = args.weights.back();
      std::fprintf(stderr, "%s, %s:\n", name.c_str(), key);
      const consensus::PlanResult p =
          consensus::plan(robot, spec, options, progress, nullptr, &pool);
      out[name][key] = to_json(p, robot);
      dump(args, name + "_" + key, p);
      extra += fmt::format("| {} | {} | {}{} | {} |\n", label, key,
                           cell(p.cen_seconds(), p.wbd_seconds(), 2), mark(p),
                           cell(p.final_residuals(), inertia_of(p, robot)));
    }
  }
  if (!extra.empty())
    table +=
        "\n| Motion | planner | CEN, WBD (s) | residuals CoM, EE, AM, rot, I (WBD-only: "
        "against the spec's seed) |\n| --- | --- | --- | --- |\n" +
        extra;
  std::printf("%s", table.c_str());
  if (!args.json.empty()) {
    std::ofstream(args.json) << out.dump(2) << "\n";
    std::fprintf(stderr, "wrote %s\n", args.json.c_str());
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "consensus_table_one: %s\n", e.what());
  return 1;
}
