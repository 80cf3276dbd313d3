// `mato campaign --motion M --trials N [--controller C] [--seed S] [--workers K] ...`: a Monte
// Carlo campaign of perturbed flights (docs/cli.md). The plan is made once (in this process, as
// `mato plan --local`, or read with --plan); each trial flies it in its own mato-sim (the
// perturbation drawn from seed S + trial) and mato-mpc on its own DDS domain, lock-step, and is
// judged over its whole log; K trials fly at once. The table goes to <out>/campaign.csv and
// <out>/campaign.md.
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include <spdlog/fmt/fmt.h>

#include "campaign_figures.hpp"
#include "campaign_flight.hpp"
#include "campaign_table.hpp"
#include "command.hpp"
#include "command_line.hpp"
#include "deploy_dir.hpp"
#include "mato/core/error.hpp"
#include "mato/dds/domain.hpp"
#include "mato/motion/motion_catalog.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/motion/trajectory_json.hpp"
#include "mato/sim/perturbation.hpp"
#include "plan_command.hpp"
#include "report_figures.hpp"

namespace mato::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDescription =
    R"(Flies one plan N times in mato-sim with model error: each trial draws a perturbation
instance (masses, inertias, CoM, friction, torque limit, armature, ground height, a push, latency,
sensor noise; --perturbation, default deploy/perturbations/nominal.yaml) from seed S + trial, and
mato-mpc (--controller) flies the plan on the lock-step clock, on DDS domain --domain-base +
worker (each of the --workers flies its trials one after another on its own domain). Each flight is judged over its whole log as the demo judges it (report::flight_metrics).
The plan: --plan FILE (mato plan --out), else planned once here as `mato plan --local` does
(saved as <out>/plan.json). Writes <out>/campaign.csv and <out>/campaign.md (one row per trial:
seed, perturbation, verdict, yaw error, worst tracking errors), <out>/figures/ (the pass rate per
perturbation knob and the final yaw errors, PNG and SVG) and <out>/trials/NNN/ (logs, the
sim log, the perturbation instance). Prints one TRIAL line per trial and the tally.
Exit status: 0 when every trial was flown (whatever the verdicts), 1 when one could not be
flown, 2 for bad arguments or files.)";

std::string resolve_motion(const std::string& motion) {
  if (fs::exists(motion)) return fs::absolute(motion).string();
  ensure(motion::MotionCatalog::is_name(motion), "motion file '{}' does not exist", motion);
  return motion::MotionCatalog(default_deploy_dir() + "/motions", "").path_of(motion);
}

// mato-sim and mato-mpc beside this binary: the build tree's services/<name>/, or installed
// in the same directory.
std::string find_service(const std::string& bin_dir, const std::string& service,
                         const std::string& name) {
  std::vector<fs::path> candidates;
  if (!bin_dir.empty()) {
    candidates = {fs::path(bin_dir) / name};
  } else {
    const fs::path self = fs::read_symlink("/proc/self/exe").parent_path();
    candidates = {self / ".." / service / name, self / name};
  }
  for (const fs::path& p : candidates)
    if (fs::is_regular_file(p)) return fs::canonical(p).string();
  fail("cannot find {} (looked in {}); pass --bin-dir", name,
       candidates.front().parent_path().string());
}

class CampaignCommand final : public Command {
 public:
  std::string name() const override { return "campaign"; }
  std::string summary() const override {
    return "Monte Carlo campaign: fly a plan N times with model error, latency, noise";
  }

  void configure(CLI::App& app) override {
    app.footer(kDescription);
    app.add_option("--motion", motion_, "motion (deploy/motions name or spec file)")->required();
    app.add_option("--trials", trials_, "number of perturbed flights")
        ->required()
        ->check(service::whole_number_in(1, 10000));
    app.add_option("--controller", controller_, "centroidal_mpc | convex_mpc | joint_pd")
        ->capture_default_str()
        ->check(CLI::IsMember({"centroidal_mpc", "convex_mpc", "joint_pd"}));
    app.add_option("--seed", seed_, "seed of trial 0 (trial i: seed + i)")
        ->capture_default_str()
        ->check(service::whole_number());
    app.add_option("--workers", workers_, "flights at once")
        ->capture_default_str()
        ->check(service::whole_number_in(1, 64));
    app.add_option("--perturbation", perturbation_,
                   "perturbation ranges YAML (default deploy/perturbations/nominal.yaml)");
    app.add_option("--plan", plan_file_, "plan file to fly (default: plan the motion here)");
    app.add_option("--out", out_, "output directory (default campaign/<motion>.<controller>)");
    app.add_option("--domain-base", domain_base_, "DDS domain of worker 0 (worker w: base + w)")
        ->capture_default_str()
        ->check(service::whole_number_in(1, static_cast<long long>(dds::kMaxDomainId)));
    app.add_option(
           "--contact", contact_,
           "mato-mpc's contact_sensing: none (the knee detector alone) | estimated | ground_truth")
        ->capture_default_str()
        ->check(CLI::IsMember({"ground_truth", "estimated", "none"}));
    app.add_option(
           "--base-state", base_state_,
           "mato-mpc's base_state: ground_truth (the sim's) | estimated (its state estimator on the noisy IMU "
           "and encoders)")
        ->capture_default_str()
        ->check(CLI::IsMember({"ground_truth", "estimated"}));
    app.add_option("--mpc-settings", mpc_settings_,
                   "YAML mapping of further mato-mpc settings for every trial (e.g. estimator: "
                   "{filter: {slip_gate: 3}}); keys the campaign sets itself are refused");
    app.add_option("--tail", tail_, "s of sim time flown past the plan's end")
        ->capture_default_str()
        ->check(service::seconds_in(0.001, 3600.0));
    app.add_option("--timeout", timeout_, "s of wall time per flight")
        ->capture_default_str()
        ->check(service::wait_seconds());
    app.add_option("--bin-dir", bin_dir_,
                   "directory of mato-sim and mato-mpc (default: beside mato)");
  }

  int run() override {
    const int flights_at_once = std::min(workers_, trials_);
    // One domain per worker, not per trial: two flights on one domain would hear each other.
    ensure(domain_base_ + static_cast<std::uint32_t>(flights_at_once) - 1 <= dds::kMaxDomainId,
           "--domain-base {} leaves {} DDS domain(s) below {} for {} flights at once (--workers)",
           domain_base_, dds::kMaxDomainId + 1 - domain_base_, dds::kMaxDomainId + 1,
           flights_at_once);
    campaign::CampaignSetup setup;
    setup.motion_file = resolve_motion(motion_);
    const std::string robots_dir =
        (fs::path(setup.motion_file).parent_path() / ".." / "robots").lexically_normal().string();
    const motion::MotionSpec spec = motion::load_motion_spec(setup.motion_file, robots_dir);
    setup.robot_yaml = fs::absolute(fs::path(robots_dir) / (spec.robot + ".yaml")).string();
    const model::Robot robot = model::load_robot(setup.robot_yaml);
    setup.perturbation_file =
        fs::absolute(perturbation_.empty() ? default_deploy_dir() + "/perturbations/nominal.yaml"
                                           : perturbation_)
            .string();
    ensure(fs::is_regular_file(setup.perturbation_file), "perturbation file '{}' does not exist",
           setup.perturbation_file);
    // Read here as mato-sim reads it, so that a bad file is one error before any trial starts
    // (each mato-sim would otherwise refuse it in turn).
    sim::load_perturbation_ranges(setup.perturbation_file);
    setup.controller = controller_;
    setup.contact = contact_;
    setup.base_state = base_state_;
    if (!mpc_settings_.empty()) setup.mpc_settings = campaign::read_mpc_settings(mpc_settings_);
    setup.tail = tail_;
    setup.wall_timeout = timeout_;
    setup.sim_executable = find_service(bin_dir_, "sim", "mato-sim");
    setup.mpc_executable = find_service(bin_dir_, "mpc", "mato-mpc");
    const char* uri = std::getenv("CYCLONEDDS_URI");
    setup.cyclone_config = uri != nullptr && *uri != '\0'
                               ? uri
                               : "file://" + default_deploy_dir() + "/dds/loopback.xml";
    ensure(setup.tail >= 2.0,
           "--tail must be >= 2 s: the whole-log verdict needs 2 s flown after the plan");
    const fs::path out =
        out_.empty() ? fs::path("campaign") / (spec.name + "." + controller_) : fs::path(out_);
    fs::create_directories(out / "trials");

    const motion::Trajectory plan = get_plan(spec, robots_dir, out);
    std::fprintf(
        stderr,
        "mato campaign: %d trial(s) of '%s' (%.2f s plan) with %s, %d at once, seeds %llu.., "
        "perturbation %s, domains %u..\n",
        trials_, spec.name.c_str(), plan.duration(), controller_.c_str(), workers_,
        static_cast<unsigned long long>(seed_), setup.perturbation_file.c_str(), domain_base_);

    std::vector<campaign::TrialResult> results(static_cast<std::size_t>(trials_));
    std::atomic<int> next{0};
    std::mutex print;
    const auto worker = [&](std::uint32_t domain) {
      for (int i = next++; i < trials_; i = next++) {
        const std::uint64_t seed = seed_ + static_cast<std::uint64_t>(i);
        const std::string dir = (out / "trials" / fmt::format("{:03d}", i)).string();
        campaign::TrialResult r = campaign::fly_trial(setup, robot, plan, i, seed, domain, dir);
        std::lock_guard lock(print);
        const report::FlightMetrics& m = r.metrics;
        std::printf(
            "TRIAL %d seed=%llu verdict=%s yaw_deg=%.1f planned_yaw_deg=%.1f yaw_err=%.1f xy_err=%.3f "
            "min_up=%.2f wall_s=%.1f%s\n",
            i, static_cast<unsigned long long>(seed), m.verdict ? "pass" : "fail", m.yaw_change_deg,
            m.planned_yaw_change_deg, m.yaw_error_deg, m.xy_error, m.min_up, r.wall_seconds,
            m.failure.empty() ? "" : (" failure=\"" + m.failure + "\"").c_str());
        std::fflush(stdout);
        results[static_cast<std::size_t>(i)] = std::move(r);
      }
    };
    std::vector<std::thread> threads;
    for (int k = 0; k < flights_at_once; ++k)
      threads.emplace_back(worker, domain_base_ + static_cast<std::uint32_t>(k));
    for (std::thread& t : threads) t.join();

    campaign::write_csv(results, (out / "campaign.csv").string());
    const std::string title =
        fmt::format("Campaign: {} with {}, {} trials, seeds {}..{}, {}", spec.name, controller_,
                    trials_, seed_, seed_ + static_cast<std::uint64_t>(trials_) - 1,
                    fs::path(setup.perturbation_file).filename().string());
    campaign::write_markdown(results, title, (out / "campaign.md").string());
    const std::vector<campaign::TrialPoint> points = campaign::points_of(results);
    draw_figures(points, out / "figures", spec.name + " with " + controller_);
    std::printf("CAMPAIGN motion=%s controller=%s trials=%d %s; table %s\n", spec.name.c_str(),
                controller_.c_str(), trials_, campaign::tally(points).c_str(),
                (out / "campaign.md").string().c_str());
    for (const campaign::TrialResult& r : results)
      if (!r.flown) return 1;
    return 0;
  }

 private:
  // The figures go beside the tables; a failed drawing loses no trial (the tables are written),
  // so it is reported and the campaign goes on.
  static void draw_figures(const std::vector<campaign::TrialPoint>& points, const fs::path& dir,
                           const std::string& title) {
    fs::create_directories(dir);
    int drawn = 0;
    for (const auto& [figure, caption] : campaign::campaign_figures(points, "campaign", title)) {
      try {
        render_figure(figure, dir.string());
        ++drawn;
      } catch (const Error& e) {
        std::fprintf(stderr, "mato campaign: figure %s not drawn: %s\n", figure.name.c_str(),
                     e.what());
      }
    }
    std::fprintf(stderr, "mato campaign: %d figure(s) in %s\n", drawn, dir.string().c_str());
  }

  motion::Trajectory get_plan(const motion::MotionSpec& spec, const std::string& robots_dir,
                              const fs::path& out) {
    if (!plan_file_.empty()) {
      ensure(fs::is_regular_file(plan_file_), "plan file '{}' does not exist", plan_file_);
      motion::Trajectory plan = motion::load_trajectory(plan_file_);
      ensure(plan.robot == spec.robot, "plan '{}' is for robot '{}', motion '{}' for '{}'",
             plan_file_, plan.robot, spec.name, spec.robot);
      return plan;
    }
    std::fprintf(stderr, "mato campaign: planning '%s' in this process (as mato plan --local)\n",
                 spec.name.c_str());
    const plan::Outcome o = plan::plan_local(spec, robots_dir, true);
    ensure(o.trajectory.has_value(), "planning '{}' {}: {}", spec.name, o.status, o.reason);
    motion::save_trajectory(*o.trajectory, (out / "plan.json").string());
    std::fprintf(stderr, "mato campaign: planned in %.1f s, saved %s\n", o.elapsed_s,
                 (out / "plan.json").string().c_str());
    return *o.trajectory;
  }

  std::string motion_, controller_ = "centroidal_mpc", perturbation_, plan_file_, out_, bin_dir_;
  std::string contact_ = "none", base_state_ = "ground_truth", mpc_settings_;
  int trials_ = 1, workers_ = 1;
  std::uint64_t seed_ = 1;
  std::uint32_t domain_base_ = 100;
  double tail_ = 5.0, timeout_ = 300.0;
};

}  // namespace

std::unique_ptr<Command> make_campaign_command() { return std::make_unique<CampaignCommand>(); }

}  // namespace mato::cli
