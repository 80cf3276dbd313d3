// `mato report [--store DIR] [--out DIR] [--compute]`: the paper's Table I and figures from the
// stored plans and sim flights (report_store.hpp), as an HTML page with PNG and SVG figures
// (drawn by gnuplot) and a Markdown summary (results.md, for docs/RESULTS.md).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "campaign_figures.hpp"
#include "command.hpp"
#include "deploy_dir.hpp"
#include "mato/consensus/plan.hpp"
#include "mato/core/error.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/motion/trajectory_json.hpp"
#include "mato/report/convergence.hpp"
#include "mato/report/figures.hpp"
#include "mato/report/flight_log.hpp"
#include "mato/report/flight_metrics.hpp"
#include "mato/report/inertia_shape.hpp"
#include "mato/report/table_one.hpp"
#include "plan_file.hpp"
#include "report_figures.hpp"
#include "report_page.hpp"
#include "report_store.hpp"
#include "view_build.hpp"
#include "view_page.hpp"

namespace mato::cli {
namespace {

namespace fs = std::filesystem;

struct Variant {
  std::string name;
  consensus::ConsensusOptions options;
};

// Table I's runs with both weight policies (tuned: the specs' own, the variants alternating and
// hierarchical; paper: one set of weights, paper_alternating and paper_hierarchical), the runs
// of the convergence stop with both (settled, paper_settled), SRBM+IK for Fig. 6 and the
// WBD-only plan for Fig. 4.
std::vector<Variant> variants_for(const std::string& motion) {
  consensus::ConsensusOptions alternating, hierarchical, settled, srbm, wbd_only;
  alternating.policy = consensus::ConsensusPolicy::fixed(3);
  hierarchical.policy = consensus::ConsensusPolicy::hierarchical();
  settled.policy =
      consensus::ConsensusPolicy::converged(report::kSettleRelativeChange, report::kSettleBudget);
  srbm.planner = consensus::PlannerKind::SrbmIk;
  wbd_only.planner = consensus::PlannerKind::WbdOnly;
  consensus::ConsensusOptions paper_alternating = alternating, paper_hierarchical = hierarchical,
                              paper_settled = settled;
  paper_alternating.weights = paper_hierarchical.weights = paper_settled.weights =
      consensus::WeightPolicy::Paper;
  std::vector<Variant> v{{"alternating", alternating},
                         {"hierarchical", hierarchical},
                         {"paper_alternating", paper_alternating},
                         {"paper_hierarchical", paper_hierarchical},
                         {"settled", settled},
                         {"paper_settled", paper_settled}};
  if (motion == "twisting_jump") v.push_back({"srbm_ik", srbm});
  if (motion == "canter") v.push_back({"wbd_only", wbd_only});
  return v;
}

constexpr const char* kTableOneEmpty =
    "No plans stored: `mato report --compute` plans the motions of Table I in this process (minutes) and "
    "fills it.";
constexpr const char* kTableOneSources =
    "Rows marked measured are the plans in this store (`mato plan --store`, `mato report --compute`); rows "
    "marked paper are the paper's Table I.";
constexpr const char* kPaperWeightsTitle = "Table I with the paper-like weights";
constexpr const char* kPaperWeights =
    "The table above uses the tuned weights (the specs' own whole-body tracking weights, per "
    "iteration). Here every plan tracks with one set of weights (consensus::WeightPolicy::Paper: "
    "the planner's, in every iteration of every motion), so the hierarchical run solves the same "
    "problem as the first alternating iteration (plans paper_alternating, paper_hierarchical).";
constexpr const char* kConvergenceTitle = "Iterations to converge";
constexpr const char* kOtherPlans =
    "Measured plans of other motions or iteration counts in this store (`mato plan --store`).";
constexpr const char* kNoFlights =
    "No flights stored (deploy/mato-dev demo and `mato execute --record` write them).";
constexpr const char* kFlightsJudged =
    "Judged over the whole log, from the plan's start to the log's end (report::flight_metrics).";

constexpr const char* kCampaigns =
    "Perturbed flights of one plan (`mato campaign --out <store>/campaigns/<name>`), each judged over "
    "its whole log; the figures below give the pass rate per perturbation knob and the final yaw "
    "errors.";

struct Flight {
  FlightEntry entry;
  report::TrackingSeries series;
  report::FlightMetrics metrics;
};

class ReportCommand final : public Command {
 public:
  std::string name() const override { return "report"; }
  std::string summary() const override {
    return "Table I and the paper's figures from stored plans and sim flights (HTML, PNG, SVG)";
  }

  void configure(CLI::App& app) override {
    app.add_option("--store", store_, "report store, an existing directory: plans/ and flights/")
        ->capture_default_str();
    app.add_option("--out", out_, "where the page goes (default <store>/report)");
    app.add_flag(
        "--compute", compute_,
        "plan whatever Table I, the convergence table and Figs. 4 and 6 need and the store lacks, "
        "in-process (fills an empty Table I)");
    app.add_option("--deploy", deploy_,
                   "deploy directory with motions/ and robots/ (default: the installed one)");
  }

  int run() override {
    ensure(
        fs::is_directory(store_),
        "report store '{}' is not a directory (it holds plans/ and flights/: create it, or name one with --store)",
        store_);
    if (out_.empty()) out_ = (fs::path(store_) / "report").string();
    if (deploy_.empty()) deploy_ = default_deploy_dir();
    fs::create_directories(out_);
    fs::create_directories(fs::path(store_) / "plans");  // inside a store that exists
    if (compute_) compute_missing_plans();
    write_table_one();
    load_flights();
    draw_plan_figures();
    draw_convergence_figures();
    draw_flight_figures();
    write_replays();
    load_campaigns();
    write_pages();
    print_flight_lines();
    if (table_one_empty()) std::printf("report: %s\n", kTableOneEmpty);
    std::printf("report: %s/index.html (%zu figures), %s/results.md\n", out_.c_str(),
                figures_.size(), out_.c_str());
    return 0;
  }

 private:
  void compute_missing_plans() {
    for (const auto& paper : report::paper_table_one()) {
      for (const Variant& variant : variants_for(paper.motion)) {
        const std::string path = plan_path(store_, paper.motion, variant.name);
        if (fs::exists(path)) continue;
        const std::string spec_path = deploy_ + "/motions/" + paper.motion + ".yaml";
        const auto spec = motion::load_motion_spec(spec_path, deploy_ + "/robots");
        const auto robot = model::load_robot(deploy_ + "/robots/" + spec.robot + ".yaml");
        std::printf("report: planning %s (%s) ...\n", paper.motion.c_str(), variant.name.c_str());
        std::fflush(stdout);
        const auto start = std::chrono::steady_clock::now();
        const consensus::PlanResult result = consensus::plan(robot, spec, variant.options);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        report::PlanRecord record = report::record_of(result, variant.name);
        record.motion = paper.motion;
        record.robot = spec.robot;
        report::save_plan_record(record, path);
        std::printf("report:   %s in %.1f s%s%s\n", record.status.c_str(), seconds,
                    record.reason.empty() ? "" : ": ", record.reason.c_str());
      }
    }
  }

  std::optional<report::PlanRecord> plan(const std::string& motion, const std::string& variant) {
    const std::string key = motion + "." + variant;
    if (!plans_.count(key)) plans_[key] = find_plan(store_, motion, variant);
    return plans_[key];
  }

  void write_table_one() {
    for (const auto& paper : report::paper_table_one()) {
      rows_.push_back(
          {paper, plan(paper.motion, "alternating"), plan(paper.motion, "hierarchical")});
      paper_rows_.push_back({paper, plan(paper.motion, "paper_alternating"),
                             plan(paper.motion, "paper_hierarchical")});
    }
    // Whatever else the store holds (`mato plan --store` of any motion and iteration count).
    for (const std::string& path : stored_plan_paths(store_)) {
      report::PlanRecord record = report::load_plan_record(path);
      const bool in_table_one =
          report::paper_row(record.motion).has_value() &&
          (record.variant == "alternating" || record.variant == "hierarchical" ||
           record.variant == "paper_alternating" || record.variant == "paper_hierarchical" ||
           record.variant == "settled" || record.variant == "paper_settled");
      if (!in_table_one) other_plans_.push_back(std::move(record));
    }
  }

  // Per Table I motion and weight policy, the run of the convergence stop (variants settled,
  // paper_settled): after how many iterations it settled (report::settled_after, the planner's
  // own test), or that the budget ran out first, and the residuals it stopped with.
  TextTable convergence_table() {
    TextTable t{{"motion", "weights", "settled after", "CEN (s)", "WBD (s)", "CoM (m)", "EE (m)",
                 "AM (kg m^2/s)", "orientation (rad)", "inertia (kg m^2)"},
                {false, false, true, true, true, true, true, true, true, true},
                {}};
    for (const auto& paper : report::paper_table_one()) {
      for (const auto& [variant, weights] :
           {std::pair{"settled", "tuned"}, std::pair{"paper_settled", "paper-like"}}) {
        const auto record = plan(paper.motion, variant);
        std::string after = "-";
        if (record && record->done()) {
          const auto n = report::settled_after(record->iterations, report::kSettleRelativeChange);
          after =
              n ? fmt::format("{}", *n) : fmt::format("not within {}", record->iterations.size());
        }
        std::vector<std::string> row{paper.paper_name, weights, after};
        for (std::string& cell : report::measured_cells(record)) row.push_back(std::move(cell));
        t.rows.push_back(std::move(row));
      }
    }
    return t;
  }

  bool convergence_empty() {
    for (const auto& paper : report::paper_table_one())
      if (plan(paper.motion, "settled") || plan(paper.motion, "paper_settled")) return false;
    return true;
  }

  TextTable other_plans_table() const {
    TextTable t{{"motion", "variant", "CEN (s)", "WBD (s)", "CoM (m)", "EE (m)", "AM (kg m^2/s)",
                 "orientation (rad)", "inertia (kg m^2)"},
                {false, false, true, true, true, true, true, true, true},
                {}};
    for (const report::PlanRecord& r : other_plans_) {
      std::vector<std::string> row{r.motion, r.variant};
      for (std::string& cell : report::measured_cells(r)) row.push_back(std::move(cell));
      t.rows.push_back(std::move(row));
    }
    return t;
  }

  void load_flights() {
    for (const FlightEntry& entry : find_flights(store_)) {
      const auto robot = load_robot_named(entry.robot);
      const motion::Trajectory trajectory = load_plan_trajectory(entry.plan_path);
      const report::FlightLog log = report::load_flight_log(entry.log_path, robot.model);
      Flight f{
          entry, report::tracking_series(log, trajectory, robot.model, entry.plan_start_s), {}};
      f.metrics = report::flight_metrics(f.series, log, trajectory);
      flights_.push_back(std::move(f));
    }
  }

  motion::MotionSpec load_spec(const std::string& motion) const {
    return motion::load_motion_spec(deploy_ + "/motions/" + motion + ".yaml", deploy_ + "/robots");
  }

  const model::Robot& load_robot_named(const std::string& name) {
    if (!robots_.count(name))
      robots_.emplace(name, model::load_robot(deploy_ + "/robots/" + name + ".yaml"));
    return robots_.at(name);
  }

  void draw(const report::Figure& figure, const std::string& caption) {
    if (figure.series.empty()) {
      missing_.push_back(caption);
      return;
    }
    render_figure(figure, out_);
    figures_.push_back({figure.name, caption});
  }

  void draw_plan_figures() {
    auto trajectory = [&](const std::string& motion, const std::string& variant) {
      const auto record = plan(motion, variant);
      return record && record->done() ? record->trajectory : motion::Trajectory{};
    };
    // The specs only when there is something to draw: a store may hold other motions.
    const report::Labelled<motion::Trajectory> canter{
        {"WBD only", trajectory("canter", "wbd_only")},
        {"one iteration", trajectory("canter", "hierarchical")},
        {"alternating", trajectory("canter", "alternating")}};
    double ground = 0.0, foot_radius = 0.0;
    if (!canter[0].second.empty() || !canter[1].second.empty() || !canter[2].second.empty()) {
      const motion::MotionSpec spec = load_spec("canter");
      ground = spec.terrain.ground_height;
      foot_radius = load_robot_named(spec.robot).config.foot_radius;
    }
    draw(
        canter_feet_figure("fig4_canter_feet", canter, {1, 2}, ground, foot_radius),
        "Fig. 4 analog: FL and HR (the paper's RR) foot-sphere centres in the canter, planned by the "
        "whole-body solver alone (tracking the spec's seed, no CEN), after one CEN-WBD iteration and "
        "after three; the line is a centre on the ground, shaded: no foot on the ground");
    const report::Labelled<motion::Trajectory> zero_g{
        {"hierarchical plan", trajectory("zero_g_reorientation", "hierarchical")},
        {"alternating plan", trajectory("zero_g_reorientation", "alternating")}};
    double target_deg = 0.0;
    if (!zero_g[0].second.empty() || !zero_g[1].second.empty()) {
      target_deg = load_spec("zero_g_reorientation").final.rpy.value_or(Vec3::Zero()).z() * 180.0 /
                   std::numbers::pi;
    }
    draw(
        reorientation_yaw_figure("fig5_zero_g_yaw", "Zero-gravity reorientation: trunk yaw", zero_g,
                                 target_deg),
        "Fig. 5 analog: trunk yaw of the zero-gravity 90 deg reorientation, planned one and three iterations, "
        "against the spec's final yaw");
    const auto consensus_plan = plan("twisting_jump", "alternating");
    const auto srbm_plan = plan("twisting_jump", "srbm_ik");
    report::Labelled<const report::PlanRecord*> axes;
    if (consensus_plan && consensus_plan->done()) axes.push_back({"CEN-WBD", &*consensus_plan});
    if (srbm_plan && srbm_plan->done()) axes.push_back({"SRBM+IK", &*srbm_plan});
    draw(
        report::semi_axes_figure("fig6_semi_axes", axes),
        "Fig. 6 analog (left): equimomental ellipsoid semi-axes of the twisting jump, CEN-WBD and SRBM+IK");
    // SRBM+IK's momentum twice: of the IK fit (A(q) v with v differentiated from the fitted q, no
    // dynamics: it is not conserved in flight) and of the rigid body the fit follows (l = I omega
    // of the SRBM solve, constant in flight), the one its planner plans with.
    const motion::Trajectory rigid_body =
        srbm_plan && srbm_plan->done() && srbm_plan->centroidal_trajectory
            ? *srbm_plan->centroidal_trajectory
            : motion::Trajectory{};
    draw(
        report::angular_momentum_z_figure(
            "fig6_momentum_z", "Twisting jump: centroidal angular momentum z",
            {{"CEN-WBD", trajectory("twisting_jump", "alternating")},
             {"SRBM+IK (IK fit)", trajectory("twisting_jump", "srbm_ik")},
             {"SRBM+IK (rigid body)", rigid_body}}),
        "Fig. 6 analog (right): centroidal angular momentum about z, CEN-WBD (whole-body plan) and "
        "SRBM+IK (its IK fit, and the single rigid body it fits)");
  }

  // Fig. 3's idea: each Table I motion's residuals per iteration, relative to iteration 1, for
  // the alternating plans of both weight policies (and a --until-settled plan when stored).
  void draw_convergence_figures() {
    std::vector<std::pair<std::string, report::PlanRecord>> kept;
    for (const auto& paper : report::paper_table_one()) {
      for (const auto& [variant, suffix] :
           {std::pair{"alternating", ""}, std::pair{"paper_alternating", " (paper-like)"},
            std::pair{"settled", " (until settled)"},
            std::pair{"paper_settled", " (paper-like, until settled)"}}) {
        const auto record = plan(paper.motion, variant);
        if (record && record->done()) kept.push_back({paper.paper_name + suffix, *record});
      }
    }
    report::Labelled<const report::PlanRecord*> plans;
    for (const auto& [label, record] : kept) plans.push_back({label, &record});
    static const char* kNames[] = {"com", "ee", "am", "orientation", "inertia"};
    static const char* kWhat[] = {"CoM", "EE", "AM", "trunk orientation (not in the paper)",
                                  "inertia (not in the paper)"};
    for (int term = 0; term < 5; ++term) {
      draw(convergence_figure(fmt::format("fig3_convergence_{}", kNames[term]),
                              fmt::format("{} residual per alternating iteration", kWhat[term]),
                              plans, term),
           fmt::format("Fig. 3 idea, the alternation converging: {} residual of each iteration "
                       "over the first's, Table I motions, tuned and paper-like weights",
                       kWhat[term]));
    }
  }

  void draw_flight_figures() {
    report::Labelled<report::TrackingSeries> twist;
    for (const Flight& f : flights_) {
      if (f.entry.motion == "twisting_jump") twist.push_back({f.entry.controller, f.series});
    }
    draw(
        report::tracking_yaw_figure("fig8_yaw", twist),
        "Fig. 8 analog (yaw): twisting jump executed in mato-sim by each controller against the plan");
    draw(report::tracking_momentum_figure("fig8_momentum", twist),
         "Fig. 8 analog (angular momentum): the same flights, angular momentum about z");
    // Every flight on its own: yaw and angular momentum against its plan, and the equimomental
    // ellipsoid of its plan (the demo's figures).
    for (const Flight& f : flights_) {
      const std::string stem = fs::path(f.entry.directory).filename().string();
      const std::string what = f.entry.motion + " with " + f.entry.controller;
      report::Figure yaw =
          report::tracking_yaw_figure("flight_" + stem + "_yaw", {{f.entry.controller, f.series}});
      yaw.title = "Yaw: " + what;
      draw(yaw, "Yaw against the plan: " + what);
      report::Figure momentum = report::tracking_momentum_figure("flight_" + stem + "_momentum",
                                                                 {{f.entry.controller, f.series}});
      momentum.title = "Angular momentum z: " + what;
      draw(momentum, "Angular momentum about z against the plan: " + what);
      const auto& robot = load_robot_named(f.entry.robot);
      report::PlanRecord shape;
      shape.centroidal_trajectory = load_plan_trajectory(f.entry.plan_path);
      shape.semi_axes = report::equimomental_semi_axes(*shape.centroidal_trajectory, robot.model);
      draw(report::semi_axes_figure("flight_" + stem + "_semi_axes", {{"plan", &shape}}),
           "Equimomental ellipsoid semi-axes of the plan's I_crb: " + f.entry.motion);
    }
  }

  // Every flight's 3D replay (mato view) in <out>/view/, the pages sharing one copy of the scripts.
  void write_replays() {
    if (flights_.empty()) return;
    const std::string dir = (fs::path(out_) / "view").string();
    write_view_assets(default_web_dir(), dir);
    for (const Flight& f : flights_) {
      ViewInputs in;
      in.plan_path = f.entry.plan_path;
      in.flight =
          ViewFlight{f.entry.log_path, f.entry.plan_start_s, f.entry.controller, f.entry.robot};
      in.motion = deploy_ + "/motions/" + f.entry.motion + ".yaml";
      const std::string stem = fs::path(f.entry.directory).filename().string();
      const std::string what = f.entry.motion + " with " + f.entry.controller;
      try {
        write_view_page(dir, stem, view_json(build_view_scene(in)));
        replays_.push_back({"view/" + stem + ".html", what});
      } catch (const Error&
                   e) {  // e.g. a motion flown from a spec outside --deploy: the rest still shows
        no_replays_.push_back(fmt::format("no 3D replay of {}: {}", what, e.what()));
      }
    }
  }

  // One line per flight on stdout, for scripts (the demo's RESULT line). The verdict is the
  // whole log's (report::flight_metrics: upright at every sample, at rest at the end, ...).
  void print_flight_lines() const {
    for (const Flight& f : flights_) {
      const auto& m = f.metrics;
      std::printf(
          "FLIGHT motion=%s controller=%s verdict=%s yaw_deg=%.1f planned_yaw_deg=%.1f yaw_err=%.1f yaw_err_after_end=%.1f xy_err=%.3f "
          "min_up=%.2f min_up_t=%.2f min_height=%.3f end_speed=%.3f end_omega=%.3f after_end=%.2f zero_g=%s "
          "final_roll_deg=%.1f final_pitch_deg=%.1f max_yaw_error_deg=%.1f max_com_error_m=%.3f max_am_error=%.2f "
          "failure=\"%s\"\n",
          f.entry.motion.c_str(), f.entry.controller.c_str(), m.verdict ? "pass" : "fail",
          m.yaw_change_deg, m.planned_yaw_change_deg, m.yaw_error_deg,
          m.max_yaw_error_after_end_deg, m.xy_error, m.min_up, m.min_up_time,
          m.min_height_after_end, m.end_speed, m.end_omega, m.time_after_end,
          m.zero_gravity ? "yes" : "no", m.final_roll_deg, m.final_pitch_deg, m.max_yaw_error_deg,
          m.max_com_error, m.max_angular_momentum_error, m.failure.c_str());
    }
  }

  // Every <store>/campaigns/<name>/campaign.csv: its tally, and its figures drawn again here.
  void load_campaigns() {
    for (const std::string& dir : find_campaigns(store_)) {
      const std::string name = fs::path(dir).filename().string();
      const std::vector<campaign::TrialPoint> points =
          campaign::read_csv((fs::path(dir) / "campaign.csv").string());
      campaigns_.push_back({name, campaign::tally(points)});
      for (auto& [figure, caption] :
           campaign::campaign_figures(points, "campaign_" + name, "campaign " + name))
        draw(figure, caption);
    }
  }

  TextTable campaigns_table() const {
    TextTable t{{"campaign", "trials"}, {false, false}, {}};
    for (const auto& [name, tally] : campaigns_) t.rows.push_back({name, tally});
    return t;
  }

  bool table_one_empty() const {
    for (const auto& row : rows_)
      if (row.alternating || row.hierarchical) return false;
    return true;
  }

  TextTable flights_table() const {
    TextTable t{
        {"motion", "controller", "verdict", "yaw change (deg)", "planned (deg)",
         "final yaw error (deg)", "xy error (m)", "min up-axis z", "end speed (m/s)",
         "end omega (rad/s)", "flown after the end (s)", "max yaw error (deg)", "max CoM error (m)",
         "max AM error (kg m^2/s)"},
        {false, false, false, true, true, true, true, true, true, true, true, true, true, true},
        {}};
    for (const Flight& f : flights_) {
      const auto& m = f.metrics;
      t.rows.push_back(
          {f.entry.motion, f.entry.controller, m.verdict ? "pass" : "fail: " + m.failure,
           fmt::format("{:.1f}", m.yaw_change_deg), fmt::format("{:.1f}", m.planned_yaw_change_deg),
           fmt::format("{:.1f}", m.zero_gravity ? m.max_yaw_error_after_end_deg : m.yaw_error_deg),
           fmt::format("{:.3f}", m.xy_error), fmt::format("{:.2f}", m.min_up),
           fmt::format("{:.3f}", m.end_speed), fmt::format("{:.3f}", m.end_omega),
           fmt::format("{:.2f}", m.time_after_end), fmt::format("{:.1f}", m.max_yaw_error_deg),
           fmt::format("{:.3f}", m.max_com_error),
           fmt::format("{:.2f}", m.max_angular_momentum_error)});
    }
    return t;
  }

  static std::string convergence_text() {
    return fmt::format(
        "Each Table I motion planned with the convergence stop (`mato plan --local "
        "--until-settled {}`, consensus::ConsensusPolicy::converged): alternate until every "
        "residual (CoM, EE, AM) moved by at most {:.0f} % of the larger of its last two values, at "
        "most {} iterations (plans settled, paper_settled). \"settled after\" is the iteration "
        "the stop ended on; \"not within N\": the budget ran out first. With a stop that depends "
        "on the residuals every solve runs to its full tolerance and budget (no intermediate "
        "ones). `mato report --compute` plans what is missing.",
        report::kSettleRelativeChange, 100.0 * report::kSettleRelativeChange,
        report::kSettleBudget);
  }

  void write_pages() {
    const ReportHeader header = current_report_header();
    const TextTable flights = flights_table();
    std::ofstream md(fs::path(out_) / "results.md");
    md << "# mato results\n\n"
       << header_markdown(header) << "\n## Table I: solve times and consensus residuals\n\n";
    if (table_one_empty()) md << kTableOneEmpty << "\n\n";
    md << kTableOneSources << "\n\n" << report::table_one_markdown(rows_);
    md << "\n### " << kPaperWeightsTitle << "\n\n"
       << kPaperWeights << "\n\n"
       << report::table_one_markdown(paper_rows_);
    const std::string convergence = convergence_text();
    md << "\n### " << kConvergenceTitle << "\n\n" << convergence << "\n\n";
    if (!convergence_empty()) md << table_markdown(convergence_table());
    if (!other_plans_.empty())
      md << "\n## Other stored plans\n\n"
         << kOtherPlans << "\n\n"
         << table_markdown(other_plans_table());
    md << "\n## Flights in mato-sim\n\n";
    if (flights_.empty()) md << kNoFlights << "\n";
    else md << kFlightsJudged << "\n\n" << table_markdown(flights);
    for (const auto& [page, what] : replays_)
      md << "\n3D replay of " << what << ": " << page << "\n";
    for (const auto& note : no_replays_) md << "\n" << note << "\n";
    if (!campaigns_.empty())
      md << "\n## Monte Carlo campaigns\n\n"
         << kCampaigns << "\n\n"
         << table_markdown(campaigns_table());
    md << "\n## Figures\n\n";
    for (const auto& [name, caption] : figures_) md << "- " << name << ".svg: " << caption << "\n";
    for (const auto& caption : missing_) md << "- not drawn (no data stored): " << caption << "\n";

    std::ofstream html(fs::path(out_) / "index.html");
    html
        << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>mato report</title>\n"
           "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
           "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}img{max-width:100%}"
           ".made{color:#555}</style>"
           "</head><body>\n<h1>mato report</h1>\n"
        << header_html(header) << "<h2>Table I: solve times and consensus residuals</h2>\n";
    if (table_one_empty()) html << "<p>" << text_html(kTableOneEmpty) << "</p>\n";
    html << "<p>" << text_html(kTableOneSources) << "</p>\n" << report::table_one_html(rows_);
    html << "<h3>" << kPaperWeightsTitle << "</h3>\n<p>" << text_html(kPaperWeights) << "</p>\n"
         << report::table_one_html(paper_rows_);
    html << "<h3>" << kConvergenceTitle << "</h3>\n<p>" << text_html(convergence) << "</p>\n";
    if (!convergence_empty()) html << table_html(convergence_table());
    if (!other_plans_.empty())
      html << "<h2>Other stored plans</h2>\n<p>" << text_html(kOtherPlans) << "</p>\n"
           << table_html(other_plans_table());
    html << "<h2>Flights in mato-sim</h2>\n";
    if (flights_.empty()) html << "<p>" << text_html(kNoFlights) << "</p>\n";
    else html << "<p>" << text_html(kFlightsJudged) << "</p>\n" << table_html(flights);
    if (!replays_.empty()) {
      html << "<p>3D replays (plan as a ghost over the flight; mato view):";
      for (const auto& [page, what] : replays_) {
        html << " <a href=\"" << page << "\">" << html_escape(what) << "</a>";
      }
      html << "</p>\n";
    }
    for (const auto& note : no_replays_) html << "<p>" << html_escape(note) << "</p>\n";
    if (!campaigns_.empty())
      html << "<h2>Monte Carlo campaigns</h2>\n<p>" << text_html(kCampaigns) << "</p>\n"
           << table_html(campaigns_table());
    html << "<h2>Figures</h2>\n";
    for (const auto& [name, caption] : figures_) {
      html << "<figure><img src=\"" << name << ".svg\" alt=\"" << name << "\"><figcaption>"
           << caption << " (<a href=\"" << name << ".png\">PNG</a>)</figcaption></figure>\n";
    }
    for (const auto& caption : missing_)
      html << "<p>Not drawn, no data stored: " << caption << "</p>\n";
    html << "</body></html>\n";
  }

  std::string store_ = "mato-store";
  std::string out_;
  std::string deploy_;
  bool compute_ = false;
  std::map<std::string, std::optional<report::PlanRecord>> plans_;
  std::map<std::string, model::Robot> robots_;
  std::vector<report::TableOneRow> rows_;
  std::vector<report::TableOneRow> paper_rows_;  // the paper-like weight policy
  std::vector<report::PlanRecord> other_plans_;  // stored, not in Table I
  std::vector<Flight> flights_;
  std::vector<std::pair<std::string, std::string>> figures_;
  std::vector<std::string> missing_;
  std::vector<std::pair<std::string, std::string>> replays_;    // page, what it shows
  std::vector<std::string> no_replays_;                         // why a flight has none
  std::vector<std::pair<std::string, std::string>> campaigns_;  // name, tally
};

}  // namespace

std::unique_ptr<Command> make_report_command() { return std::make_unique<ReportCommand>(); }

}  // namespace mato::cli
