#pragma once
// `mato plan`: a motion spec in, a plan out, over DDS (mato-cen + mato-wbd) or in this process
// (--local). The pieces: plan_command.cpp (options, flow), plan_command_remote.cpp (the DDS
// client), plan_command_local.cpp (consensus::plan), plan_command_output.cpp (files, Table I
// row, the --json line).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "mato/check/report.hpp"
#include "mato/consensus/options.hpp"
#include "mato/dds/sample.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/motion/residuals.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/report/plan_record.hpp"

namespace mato::cli {

std::unique_ptr<Command> make_plan_command();

namespace plan {

struct IterationLine {
  int iteration = 0;
  double cen_s = 0.0;
  double wbd_s = 0.0;
  motion::ConsensusResiduals residuals;
  std::string
      wbd_message;      // the whole-body solver's words, with its constraint figures (local plans)
  bool wbd_ran = true;  // false when the iteration stopped after its CEN solve
};

// What either pipeline produced.
struct Outcome {
  std::string status = "failed";  // done | failed | cancelled
  std::string reason;
  std::vector<IterationLine> iterations;
  std::optional<motion::Trajectory> trajectory;  // when done
  std::optional<check::CheckReport> check;       // mato::check's report of the trajectory
  double elapsed_s = 0.0;                        // wall clock seen by the client
  // The end came from the planner (done, or its own failure or cancel), not from this client
  // giving up (no mato-cen, --timeout, --worker-wait).
  bool planner_ended = false;
  // The planner's whole result (with the CEN solution's ellipsoid) when it ran in this process.
  std::optional<report::PlanRecord> record;
  // Which planner made it (--planner; over DDS the one the request asked mato-cen for).
  consensus::PlannerKind planner = consensus::PlannerKind::Consensus;
  bool done() const { return status == "done"; }
};

// One live line on stderr: rewritten in place on a terminal, one line per change otherwise.
class ProgressLine {
 public:
  ProgressLine();
  void show(const std::string& text, bool changed);
  void finish();

 private:
  bool tty_;
  bool open_ = false;
  std::size_t width_ = 0;
};

std::string progress_text(int iteration, int max_iterations, const std::string& stage,
                          const motion::ConsensusResiduals* residuals, double elapsed_s);

struct RemoteOptions {
  std::uint64_t plan_id = 0;  // of the single plan (the batch form takes each plan's own)
  double timeout_s = 900.0;   // for all of them
  // Without a reader of the requests (a mato-cen) after this long, no plan can come: give up
  // with that reason instead of waiting out timeout_s. 0: wait for one the whole timeout.
  double planner_wait_s = 10.0;
  // While mato-cen says a plan waits with no mato-wbd worker on its roster (dds/plan_wait.hpp)
  // for this long, give that plan up (cancelled on mato-cen) with that reason; a worker may
  // still join meanwhile. 0: wait as long as mato-cen does (its worker_wait).
  double worker_wait_s = 10.0;
  bool quiet = false;  // no progress line
};
// `request`: a whole spec (dds::to_msg) or a motion named for mato-cen's motions directory.
Outcome plan_remote(dds::Sample<mato_msg_PlanRequest>& request, const RemoteOptions& options);
// A batch: every request sent at once, all followed until each is done (or the timeout);
// the outcomes in the order of `plans`.
struct RemotePlan {
  dds::Sample<mato_msg_PlanRequest> request;
  std::uint64_t plan_id = 0;
};
std::vector<Outcome> plan_remote(std::vector<RemotePlan>& plans, const RemoteOptions& options);
// How a --local plan is made.
struct LocalPlan {
  // ConsensusPolicy::converged's relative change (stop once the residuals settle, at most the
  // spec's iterations); none: the spec's fixed count.
  std::optional<double> settle;
  consensus::WeightPolicy weights = consensus::WeightPolicy::Tuned;    // --weights
  consensus::PlannerKind planner = consensus::PlannerKind::Consensus;  // --planner
};
Outcome plan_local(const motion::MotionSpec& spec, const std::string& robots_dir, bool quiet,
                   const LocalPlan& how = {});

// Output.
double final_yaw_deg(const motion::Trajectory& trajectory);  // unwrapped along the knots
std::string json_line(const Outcome& outcome);
std::string table_row(const std::string& motion, int iterations, const Outcome& outcome,
                      bool with_header);
void write_csv(const motion::Trajectory& trajectory, const std::string& path);
// The report store's name for a plan of `iterations` alternating iterations (0: unknown):
// hierarchical (1), alternating (3, Table I's), alternating_x<N>, settled (--until-settled);
// prefixed paper_ with the paper-like weights; srbm_ik or wbd_only for those planners.
std::string store_variant(int iterations, bool settled,
                          consensus::WeightPolicy weights = consensus::WeightPolicy::Tuned,
                          consensus::PlannerKind planner = consensus::PlannerKind::Consensus);
// The outcome as a report::PlanRecord of `motion` (mato report's store, report_store.hpp): the
// planner's own record when it ran here, else one made of the statuses and the trajectory.
report::PlanRecord plan_record(const std::string& motion, const std::string& robot,
                               const std::string& variant, const Outcome& outcome);
// Runs mato::check on the outcome's trajectory (robot <robots_dir>/<spec.robot>.yaml).
void check_outcome(Outcome& outcome, const motion::MotionSpec& spec, const std::string& robots_dir);

}  // namespace plan
}  // namespace mato::cli
