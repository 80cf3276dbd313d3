// `mato plan --motion FILE [--iterations N | --hierarchical] [--out plan.json] [--json] [--local]
// [--weights tuned|paper] [--planner consensus|srbm_ik|wbd_only] [--timeout S]`: plans a motion
// with the planning services over DDS (or in this process with
// --local), shows the progress, writes the trajectory and prints its Table I row. Several
// motions (`--motion A B C`) or iteration counts (`--iterations 1 2 3`) are a batch: every
// motion with every count, sent at once over DDS, waited for together, one row (one JSON line)
// each.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>

#include <spdlog/fmt/fmt.h>

#include "check_report_json.hpp"
#include "command_line.hpp"
#include "deploy_dir.hpp"
#include "mato/core/error.hpp"
#include "mato/dds/convert_plan.hpp"
#include "mato/motion/motion_catalog.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/motion/trajectory_json.hpp"
#include "plan_command.hpp"
#include "plan_id.hpp"
#include "planner_choice.hpp"
#include "report_store.hpp"

namespace mato::cli {
namespace {

constexpr const char* kDescription =
    R"(Sends the motion as a PlanRequest to mato-cen (which runs the centroidal solves and hands
each whole-body solve to a mato-wbd worker) on the DDS domain of MATO_DOMAIN_ID (0 by default;
CYCLONEDDS_URI picks the Cyclone profile), shows the progress on stderr, and once the plan is
done writes the trajectory and prints its Table I row (CEN and WBD seconds summed over the
iterations; CoM, EE and AM residuals of the last iteration: the sum over knots of the Euclidean
norm of the CEN - WBD error; the trunk orientation residual, rad, and the inertia residual, kg m^2:
CEN's inertia against I_crb(q) of the whole-body knots, neither in the paper); a plan that is not
done prints its reason instead. --local runs the same alternation in this process without DDS.
--planner and --weights travel in the PlanRequest (planner_kind, weights): mato-cen runs the
SRBM+IK CEN solve and the WBD-only seed, the mato-wbd worker the IK fit or the whole-body solve
with those weights.

--store DIR keeps the plan in the report store DIR (an existing directory; `mato report --store
DIR` reads it) as plans/<motion>.<variant>.json, the variant from the iteration count:
hierarchical (1), alternating (3: Table I's), alternating_x<N>, settled (--until-settled);
paper_<variant> with --weights paper, srbm_ik or wbd_only with --planner. The
report's Table I shows the four paper motions' alternating and hierarchical plans as its
"measured" rows; every other stored plan is listed below it. A plan that the planner did not end
(no mato-cen, --timeout, --worker-wait, Ctrl-C) is not stored.

--out plan.json writes the trajectory as JSON (mato.trajectory format) and as CSV beside it
(plan.csv). Every plan of a motion file is judged by `mato check` (docs/check.md): its table
goes to stderr (only the verdict with --quiet) and its figures into plan.json as an extra
"check" object; the exit status stays that of the planner. --json prints one JSON line on stdout instead of the table:
  {"status": "done"|"failed"|"cancelled", "reason", "cen_s", "wbd_s",
   "residuals": {"com", "ee", "am", "orientation", "inertia"}, "final_yaw_deg", "iterations": [{"cen_s", "wbd_s", "residuals", "wbd_message"}]}
Exit status: 0 when the plan is done, 1 when it failed, was cancelled or timed out, 2 for bad
arguments or files. Ctrl-C cancels the plan on mato-cen.

Waits that cannot succeed end with their reason: with no mato-cen on the domain after
--planner-wait; while mato-cen says the plan waits with no mato-wbd worker on its roster (none
alive; a worker may still join) for --worker-wait, the plan is cancelled there and fails with
that reason.

Several motions (--motion A B C, files or names, a motion may repeat) are a batch: every
request is sent at once with its own plan id, so the mato-cen of the domain plan them side by
side; the progress line counts them; once all have ended, one row (with --json one line on
stdout) per motion in the order given. Several iteration counts (--iterations 1 2 3) make a batch
too: each motion once per count, motion by motion in the order given. Exit status 0 when every
plan is done. A batch runs over DDS only and takes neither --out nor --plan-id.)";

class PlanCommand final : public Command {
 public:
  std::string name() const override { return "plan"; }
  std::string summary() const override {
    return "plan a motion with mato-cen + mato-wbd over DDS (or --local), write the trajectory, print Table I";
  }

  void configure(CLI::App& app) override {
    app.footer(kDescription);
    app.add_option(
           "--motion", motion_paths_,
           "motion spec (deploy/motions/*.yaml), or the name of one: in mato-cen's motions directory, with "
           "--local in deploy/motions; several: a batch over DDS")
        ->required();
    auto* iterations =
        app.add_option(
               "--iterations", iterations_,
               "alternating CEN-WBD iterations (default: the spec's); several: a batch, each "
               "motion once per count")
            ->check(service::whole_number_in(1, 64));
    app.add_flag("--hierarchical", hierarchical_, "one iteration: CEN, then WBD tracking it")
        ->excludes(iterations);
    app.add_option("--out", out_path_, "trajectory file (JSON; a CSV is written beside it)");
    app.add_flag("--json", json_, "print one machine-readable JSON line on stdout");
    auto* local = app.add_flag("--local", local_, "plan in this process, without DDS");
    app.add_option(
           "--until-settled", settle_,
           "--local: stop before --iterations once every residual changed by at most this fraction "
           "between two iterations (e.g. 0.05)")
        ->check(CLI::Range(1e-6, 1.0))
        ->needs(local)
        ->excludes("--hierarchical");
    app.add_option("--weights", weights_,
                   "whole-body tracking weights, tuned (the spec's own, per iteration) or paper "
                   "(one set for every iteration and motion, docs/consensus.md)")
        ->check(CLI::IsMember({"tuned", "paper"}))
        ->capture_default_str();
    app.add_option(
           "--planner", planner_,
           "consensus (CEN-WBD alternation), srbm_ik (one rigid-body CEN solve and IK, "
           "Fig. 6-7) or wbd_only (one whole-body solve of the spec's seed, no CEN, Fig. 4)")
        ->check(CLI::IsMember({"consensus", "srbm_ik", "wbd_only"}))
        ->capture_default_str();
    app.add_option("--timeout", timeout_s_, "seconds to wait for the plan (DDS)")
        ->check(service::wait_seconds())
        ->capture_default_str();
    app.add_option(
           "--planner-wait", planner_wait_s_,
           "seconds for a mato-cen to appear on the DDS domain before giving up (0: the whole --timeout)")
        ->check(service::seconds_in(0.0, 86400.0))
        ->capture_default_str();
    app.add_option(
           "--worker-wait", worker_wait_s_,
           "seconds a plan may wait while its mato-cen has no mato-wbd worker on its roster before giving up "
           "(0: as long as mato-cen waits)")
        ->check(service::seconds_in(0.0, 86400.0))
        ->capture_default_str();
    app.add_option("--robots", robots_dir_,
                   "robot directory (default: robots/ beside the motion's folder)");
    app.add_option("--plan-id", plan_id_,
                   "plan id (default: random; re-using one gets that plan's result again)")
        ->check(service::whole_number());
    app.add_option("--store", store_,
                   "report store (an existing directory) that keeps the plan for `mato report`: "
                   "<DIR>/plans/<motion>.<variant>.json");
    app.add_flag("--quiet", quiet_, "no progress line");
  }

  int run() override {
    namespace fs = std::filesystem;
    // Before any planning: a plan made for a store that is not there would be lost.
    ensure(
        store_.empty() || fs::is_directory(store_),
        "report store '{}' is not a directory (--store keeps plans in an existing store, as `mato report "
        "--store` reads it: create it first)",
        store_);
    if (motion_paths_.size() > 1 || iterations_.size() > 1) return run_batch();
    motion_path_ = motion_paths_.front();
    if (!fs::exists(motion_path_) && !local_) return run_named();
    if (!fs::exists(motion_path_)) {  // --local NAME: the file mato-cen would plan for NAME
      ensure(motion::MotionCatalog::is_name(motion_path_), "motion file '{}' does not exist",
             motion_path_);
      const std::string deploy = default_deploy_dir();
      motion_path_ = motion::MotionCatalog(deploy + "/motions", "").path_of(motion_path_);
    }
    if (robots_dir_.empty())
      robots_dir_ =
          (fs::path(motion_path_).parent_path() / ".." / "robots").lexically_normal().string();
    motion::MotionSpec spec = motion::load_motion_spec(motion_path_, robots_dir_);
    if (hierarchical_) spec.options.consensus_iterations = 1;
    else if (!iterations_.empty()) spec.options.consensus_iterations = iterations_.front();
    const std::uint64_t id = plan_id_ != 0 ? plan_id_ : fresh_plan_id();
    if (!quiet_)
      std::fprintf(stderr, "mato plan: %s, %d iteration(s), %s\n", spec.name.c_str(),
                   spec.options.consensus_iterations,
                   local_ ? "in this process" : fmt::format("plan id {} over DDS", id).c_str());

    plan::Outcome outcome;
    if (local_) {
      outcome = plan::plan_local(spec, robots_dir_, quiet_, {settle_, weights(), planner()});
    } else {
      dds::Sample<mato_msg_PlanRequest> request = dds::to_msg(spec, id);
      service::set_planner_choice(request.get(), choice());
      outcome = plan::plan_remote(request, {.plan_id = id,
                                            .timeout_s = timeout_s_,
                                            .planner_wait_s = planner_wait_s_,
                                            .worker_wait_s = worker_wait_s_,
                                            .quiet = quiet_});
      outcome.planner = planner();
    }
    plan::check_outcome(outcome, spec, robots_dir_);
    // A settled plan may stop before the spec's count: the row says how many ran.
    const int iterations = settle_ || planner() != consensus::PlannerKind::Consensus
                               ? static_cast<int>(outcome.iterations.size())
                               : spec.options.consensus_iterations;
    store(spec.name, spec.robot,
          plan::store_variant(spec.options.consensus_iterations, settle_.has_value(), weights(),
                              planner()),
          outcome);
    return report(spec.name, iterations, outcome);
  }

 private:
  // --motion NAME (no such file) over DDS: mato-cen plans <its motions directory>/NAME.yaml.
  int run_named() {
    ensure(motion::MotionCatalog::is_name(motion_path_), "motion file '{}' does not exist",
           motion_path_);
    const std::uint64_t id = plan_id_ != 0 ? plan_id_ : fresh_plan_id();
    dds::Sample<mato_msg_PlanRequest> request;  // duration 0, no schedule: a motion by name
    dds::assign(request->motion, motion_path_, "--motion");
    request->options.consensus_iterations =
        requested_iterations(iterations_.empty() ? 0 : iterations_.front());
    service::set_planner_choice(request.get(), choice());
    if (!quiet_)
      std::fprintf(stderr, "mato plan: motion '%s' by name, plan id %llu over DDS\n",
                   motion_path_.c_str(), static_cast<unsigned long long>(id));
    plan::Outcome outcome = plan::plan_remote(request, {.plan_id = id,
                                                        .timeout_s = timeout_s_,
                                                        .planner_wait_s = planner_wait_s_,
                                                        .worker_wait_s = worker_wait_s_,
                                                        .quiet = quiet_});
    outcome.planner = planner();
    const int iterations = static_cast<int>(outcome.iterations.size());
    store(motion_path_, "", plan::store_variant(iterations, false, weights(), planner()), outcome);
    return report(motion_path_, iterations, outcome);
  }

  // 0: the spec's (mato-cen's file's for a motion by name).
  std::uint32_t requested_iterations(int count) const {
    return hierarchical_ ? 1u : static_cast<std::uint32_t>(count);
  }

  // Several --motion or --iterations: all sent at once, followed together, reported in order.
  int run_batch() {
    namespace fs = std::filesystem;
    ensure(!local_,
           "--local plans one motion; a batch (several --motion or --iterations) runs over DDS");
    ensure(out_path_.empty(),
           "--out writes one plan; a batch (several --motion or --iterations) has no --out");
    ensure(plan_id_ == 0, "--plan-id names one plan; each plan of a batch gets a fresh id");
    const std::vector<int> counts = iterations_.empty() ? std::vector<int>{0} : iterations_;
    struct Item {
      std::string name;
      std::optional<motion::MotionSpec> spec;  // nullopt: named for mato-cen's motions directory
      std::string robots_dir;
    };
    std::vector<Item> items;
    std::vector<plan::RemotePlan> plans;
    for (const std::string& path : motion_paths_) {
      for (const int count : counts) {
        Item item{path, std::nullopt, robots_dir_};
        dds::Sample<mato_msg_PlanRequest> request;
        if (fs::exists(path)) {
          if (item.robots_dir.empty())
            item.robots_dir =
                (fs::path(path).parent_path() / ".." / "robots").lexically_normal().string();
          item.spec = motion::load_motion_spec(path, item.robots_dir);
          if (hierarchical_) item.spec->options.consensus_iterations = 1;
          else if (count > 0) item.spec->options.consensus_iterations = count;
          item.name = item.spec->name;
          request = dds::to_msg(*item.spec, 0);
        } else {
          ensure(motion::MotionCatalog::is_name(path), "motion file '{}' does not exist", path);
          dds::assign(request->motion, path, "--motion");
          request->options.consensus_iterations = requested_iterations(count);
        }
        service::set_planner_choice(request.get(), choice());
        plans.push_back({std::move(request), fresh_plan_id()});
        items.push_back(std::move(item));
      }
    }
    if (!quiet_) std::fprintf(stderr, "mato plan: a batch of %zu plans over DDS\n", items.size());
    std::vector<plan::Outcome> outcomes =
        plan::plan_remote(plans, {.timeout_s = timeout_s_,
                                  .planner_wait_s = planner_wait_s_,
                                  .worker_wait_s = worker_wait_s_,
                                  .quiet = quiet_});
    bool all_done = true, header = true;
    for (plan::Outcome& outcome : outcomes) outcome.planner = planner();
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (items[i].spec) plan::check_outcome(outcomes[i], *items[i].spec, items[i].robots_dir);
      const int iterations = items[i].spec ? items[i].spec->options.consensus_iterations
                                           : static_cast<int>(outcomes[i].iterations.size());
      store(items[i].name, items[i].spec ? items[i].spec->robot : "",
            plan::store_variant(iterations, false, weights(), planner()), outcomes[i]);
      all_done = report(items[i].name, iterations, outcomes[i], header) == 0 && all_done;
      header = header && !outcomes[i].done();  // the header goes with the first row
    }
    return all_done ? 0 : 1;
  }

  // --store: the plan as a record of the report store. Only a plan the planner ended (done, or
  // failed with its reason) is kept; one given up here (no mato-cen, --timeout, --worker-wait)
  // or cancelled is not a plan and leaves a stored one of the same motion and variant in place.
  void store(const std::string& motion_name, const std::string& robot, const std::string& variant,
             const plan::Outcome& outcome) const {
    namespace fs = std::filesystem;
    if (store_.empty()) return;
    if (!outcome.done() && !(outcome.status == "failed" && outcome.planner_ended)) {
      std::fprintf(stderr, "mato plan: not stored in %s: the planner did not end the plan (%s)\n",
                   store_.c_str(), outcome.status.c_str());
      return;
    }
    fs::create_directories(fs::path(store_) / "plans");  // inside a store that exists
    const std::string path = plan_path(store_, motion_name, variant);
    report::save_plan_record(plan::plan_record(motion_name, robot, variant, outcome), path);
    if (!quiet_)
      std::fprintf(stderr, "mato plan: stored %s (mato report --store %s)\n", path.c_str(),
                   store_.c_str());
  }

  int report(const std::string& motion_name, int iterations, const plan::Outcome& outcome,
             bool header = true) {
    namespace fs = std::filesystem;
    if (outcome.check && !quiet_)
      std::fprintf(stderr, "%s", check::format_table(*outcome.check).c_str());
    if (outcome.check && quiet_)
      std::fprintf(stderr, "mato plan: check %s (%d checks fail)\n",
                   outcome.check->passed() ? "PASS" : "FAIL", outcome.check->failed_count());
    if (outcome.trajectory && !out_path_.empty()) {
      if (outcome.check) {  // the trajectory with the checker's figures as an extra "check" object
        save_trajectory_with_check(motion::trajectory_to_json(*outcome.trajectory), *outcome.check,
                                   out_path_);
      } else {
        motion::save_trajectory(*outcome.trajectory, out_path_);
      }
      fs::path csv = out_path_;
      csv.replace_extension(".csv");
      plan::write_csv(*outcome.trajectory, csv.string());
      if (!quiet_)
        std::fprintf(stderr, "mato plan: wrote %s and %s\n", out_path_.c_str(), csv.c_str());
    }
    // A plan that is not done has no Table I row (its figures would read as zeros), only its
    // reason.
    if (outcome.done()) {
      const std::string row = plan::table_row(motion_name, iterations, outcome, header);
      (json_ ? std::cerr : std::cout) << row << std::endl;
    }
    if (json_) std::cout << plan::json_line(outcome) << std::endl;
    if (!outcome.done())
      std::fprintf(stderr, "mato plan: %s: %s\n", outcome.status.c_str(), outcome.reason.c_str());
    return outcome.done() ? 0 : 1;
  }

  consensus::WeightPolicy weights() const { return consensus::weight_policy_from_string(weights_); }
  consensus::PlannerKind planner() const { return consensus::planner_kind_from_string(planner_); }
  service::PlannerChoice choice() const { return {planner(), weights()}; }

  std::vector<std::string> motion_paths_;
  std::string motion_path_;  // the one of a single plan
  std::string weights_ = "tuned";
  std::string planner_ = "consensus";
  std::vector<int> iterations_;  // empty: the spec's
  bool hierarchical_ = false;
  std::optional<double> settle_;
  std::string out_path_;
  bool json_ = false;
  bool local_ = false;
  double timeout_s_ = 900.0;
  double planner_wait_s_ = 10.0;
  double worker_wait_s_ = 10.0;
  std::string robots_dir_;
  std::uint64_t plan_id_ = 0;
  std::string store_;
  bool quiet_ = false;
};

}  // namespace

std::unique_ptr<Command> make_plan_command() { return std::make_unique<PlanCommand>(); }

namespace plan {

ProgressLine::ProgressLine() : tty_(isatty(STDERR_FILENO) == 1) {}

void ProgressLine::show(const std::string& text, bool changed) {
  if (tty_) {
    std::fprintf(stderr, "\r%-*s", static_cast<int>(width_), text.c_str());
    width_ = std::max(width_, text.size());
    open_ = true;
  } else if (changed) {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (tty_ && open_) std::fprintf(stderr, "\n");
  open_ = false;
}

std::string progress_text(int iteration, int max_iterations, const std::string& stage,
                          const motion::ConsensusResiduals* residuals, double elapsed_s) {
  std::string text = fmt::format("iteration {}/{} {}", iteration, max_iterations, stage);
  if (residuals)
    text += fmt::format(" | CoM {:.3f} m, EE {:.3f} m, AM {:.3f} kg m^2/s", residuals->com,
                        residuals->ee, residuals->am);
  return text + fmt::format(" | {:.1f} s", elapsed_s);
}

}  // namespace plan
}  // namespace mato::cli
