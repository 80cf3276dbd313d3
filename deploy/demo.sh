#!/usr/bin/env bash
# The end-to-end demo, called by `deploy/mato-dev demo` after the build: the paper's headline
# result with every piece as its own process over DDS (loopback profile).
#
#   1. mato-cen and mato-wbd start; `mato plan` sends the motion to them and waits for the
#      alternating CEN-WBD plan (3 iterations, the paper's);
#   2. mato-sim (ODE, lock-step clock: deterministic whatever the machine's load) and mato-mpc
#      start; mato-mpc receives the latched plan, stands the robot at its first pose and flies it;
#      `mato execute` records when the plan started;
#   3. everything is stopped with SIGTERM and must exit cleanly;
#   4. `mato report` turns the plan and the sim log into a short report and figures (PNG + SVG).
#   The flight lasts until 5 s past the plan's duration (at least 2 s after the plan's end: the
#   robot stands on the MPC after the plan) and is judged over the whole log (mato report).
# The last line is one machine-readable summary:
#   RESULT motion=... controller=... verdict=pass|fail yaw_deg=... planned_yaw_deg=... yaw_err=...
#          xy_err=... min_up=... min_height=... end_speed=... end_omega=... after_end=... plan_s=...
#          cen_s=... wbd_s=... res_com=... res_ee=... res_am=...
#   verdict: the whole log from the plan's start to its end (report::flight_metrics, docs/control.md):
#   upright at every sample (up-axis z >= 0.8; not for zero gravity), base above half the plan's
#   final height after the plan, at rest at the end (mean |v| < 0.15 m/s, |omega| < 0.3 rad/s over
#   the last 0.2 s), final yaw and base xy against the plan's (zero gravity: yaw within 5 deg of the
#   plan's final yaw at every sample after its end), and at least 2 s flown after the plan.
#
# Usage: demo.sh BUILD_DIR [--motion NAME|FILE] [--controller centroidal_mpc|convex_mpc|joint_pd]
#                          [--iterations N] [--contact ground_truth|estimated|none]
#                          [--planner consensus|srbm_ik|wbd_only]
#   --planner: srbm_ik or wbd_only plans the motion with that baseline in this process instead
#   (`mato plan --local --planner P`, no mato-cen / mato-wbd) and flies the plan file with
#   `mato execute --plan FILE --force`: the SRBM+IK plan fails mato check (an IK fit has no
#   dynamics), and the point is to see how the controller copes (the paper's Fig. 7). Its
#   flight is recorded as controller <controller>+<planner>.
#   --contact: where mato-mpc's touchdown handler gets contact flags besides its knee-impact
#   detector: none (the default: the knee detector alone, from the measured joint rates, as on
#   the Mini Cheetah, which has no foot sensors), its own estimate from the joint torques
#   (estimated), or the simulator's flags (ground_truth, for comparison).
# Files: BUILD_DIR/demo/flights/<motion>.<controller>/ (logs, plan, sim log, report/).
set -euo pipefail
build_dir=$(cd "$1" && pwd)
shift
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
motion=twisting_jump
controller=centroidal_mpc
iterations=3
contact=none
planner=consensus
while [ $# -gt 0 ]; do
  case "$1" in
    --motion) motion=$2; shift 2 ;;
    --controller) controller=$2; shift 2 ;;
    --iterations) iterations=$2; shift 2 ;;
    --contact) contact=$2; shift 2 ;;
    --planner) planner=$2; shift 2 ;;
    *) echo "demo: unknown option $1 (--motion, --controller, --iterations, --contact, --planner)" >&2; exit 2 ;;
  esac
done
case "$motion" in
  */*|*.yaml) motion_file=$(cd "$(dirname "$motion")" && pwd)/$(basename "$motion") ;;
  *) motion_file=$repo/deploy/motions/$motion.yaml ;;
esac
[ -f "$motion_file" ] || { echo "demo: no motion file $motion_file" >&2; exit 2; }
motion=$(basename "$motion_file" .yaml)
case "$controller" in
  centroidal_mpc|convex_mpc|joint_pd) ;;
  *) echo "demo: unknown controller '$controller' (centroidal_mpc, convex_mpc, joint_pd)" >&2; exit 2 ;;
esac
case "$planner" in
  consensus) label=$controller ;;
  srbm_ik|wbd_only) label=$controller+$planner ;;
  *) echo "demo: unknown planner '$planner' (consensus, srbm_ik, wbd_only)" >&2; exit 2 ;;
esac
robot=$(sed -n 's/^robot: *\([a-z0-9_]*\).*/\1/p' "$motion_file")
duration=$(sed -n 's/^duration: *\([0-9.]*\).*/\1/p' "$motion_file")
robot_yaml=$repo/deploy/robots/$robot.yaml

export CYCLONEDDS_URI=file://$repo/deploy/dds/loopback.xml
export MATO_DOMAIN_ID=${MATO_DOMAIN_ID:-42}
store=$build_dir/demo
run=$store/flights/$motion.$label
rm -rf "$run"
mkdir -p "$run"
bin() { echo "$build_dir/services/$1/$2"; }
mato=$(bin cli mato)
for exe in "$mato" "$(bin cen mato-cen)" "$(bin wbd mato-wbd)" "$(bin sim mato-sim)" "$(bin mpc mato-mpc)"; do
  [ -x "$exe" ] || { echo "demo: $exe is not built (deploy/mato-dev build)" >&2; exit 2; }
done
start_s=$(date +%s.%N)
elapsed() { awk -v a="$start_s" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

pids=()
names=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
}
trap cleanup EXIT
start() {  # name, command...: a background service whose output goes to $run/<name>.log
  local name=$1
  shift
  "$@" >"$run/$name.log" 2>&1 &
  pids+=($!)
  names+=("$name")
}
# SIGTERM every service still running and check each exits with 0 within 10 s.
stop_all() {
  local i status ok=0
  for i in "${!pids[@]}"; do kill -TERM "${pids[$i]}" 2>/dev/null || true; done
  for i in "${!pids[@]}"; do
    status=0
    timeout 10 tail --pid="${pids[$i]}" -f /dev/null || { echo "demo: ${names[$i]} ignored SIGTERM, killing it"; kill -KILL "${pids[$i]}" 2>/dev/null || true; ok=1; }
    wait "${pids[$i]}" || status=$?
    if [ "$status" -ne 0 ]; then
      echo "demo: ${names[$i]} exited with status $status (log: $run/${names[$i]}.log)"
      tail -n 5 "$run/${names[$i]}.log" | sed 's/^/    /'
      ok=1
    fi
  done
  pids=()
  names=()
  return $ok
}

echo "== mato demo: $motion ($robot) with $controller, $planner plan; DDS loopback profile, domain $MATO_DOMAIN_ID"
echo "   files: $run"

plan_id=$(( $(date +%s) % 1000000 * 1000 + $$ % 1000 ))
plan_started=$(date +%s.%N)
if [ "$planner" = consensus ]; then
  echo "-- planning: mato-cen + mato-wbd, 'mato plan' ($iterations alternating iterations)"
  start mato-cen "$(bin cen mato-cen)" --robots "$repo/deploy/robots" --log-level info
  start mato-wbd "$(bin wbd mato-wbd)" --robots "$repo/deploy/robots" --threads 2 --log-level info
  plan_command=("$mato" plan --motion "$motion_file" --iterations "$iterations" --plan-id "$plan_id")
else
  echo "-- planning: 'mato plan --local --planner $planner' (in this process)"
  plan_command=("$mato" plan --motion "$motion_file" --local --planner "$planner")
fi
if ! "${plan_command[@]}" --json --out "$run/plan.json" --timeout 600 >"$run/plan.jsonl" \
    2>"$run/plan.progress"; then
  tail -n 3 "$run/plan.progress"
  echo "RESULT motion=$motion controller=$label verdict=fail yaw_deg=nan planned_yaw_deg=nan yaw_err=nan xy_err=nan min_up=nan min_height=nan end_speed=nan end_omega=nan after_end=nan plan_s=nan cen_s=nan wbd_s=nan res_com=nan res_ee=nan res_am=nan"
  exit 1
fi
plan_s=$(awk -v a="$plan_started" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
grep -v '^{' "$run/plan.progress" | tail -n 2
plan_json=$(tail -n 1 "$run/plan.jsonl")
# The --json line's keys are sorted (nlohmann::json): the top-level cen_s is the first "cen_s",
# the top-level residuals and wbd_s are the last ones (after "iterations").
first() { grep -o "\"$1\":[-0-9.eE+]*" <<<"$2" | head -1 | cut -d: -f2; }
last() { grep -o "\"$1\":[-0-9.eE+]*" <<<"$2" | tail -1 | cut -d: -f2; }
num() { awk -v x="$1" 'BEGIN { printf "%.4g", x }'; }
cen_s=$(num "$(first cen_s "$plan_json")")
wbd_s=$(num "$(last wbd_s "$plan_json")")
res_com=$(num "$(last com "$plan_json")")
res_ee=$(num "$(last ee "$plan_json")")
res_am=$(num "$(last am "$plan_json")")
printf '   planned in %s s (CEN %s s, WBD %s s); residuals CoM %s m, EE %s m, AM %s kg m^2/s\n' \
  "$plan_s" "$cen_s" "$wbd_s" "$res_com" "$res_ee" "$res_am"

echo "-- flight: mato-sim (ODE, lock-step) + mato-mpc ($controller), 'mato execute' records the start"
gravity=$(sed -n 's/^gravity: *\[\(.*\)\].*/\1/p' "$motion_file")
cat >"$run/mato-mpc.yaml" <<EOF
# mato-mpc for the demo: the sim's lock-step clock, no real-time privileges needed.
robot: $robot_yaml
loop: {rate_hz: 500, clock: lockstep, fifo_priority: 0, lock_memory: false}
status_rate_hz: 20
# The sim role: mato-sim's status stands for the gateway's health; this run's own record of
# executed plan ids (a plan id is never flown twice).
start_checks: {health: sim}
executed_plans_file: executed-plans
contact_sensing: $contact
${gravity:+gravity: [$gravity]}
control:
  controller: $controller
  # After the plan: the MPC's stand, no timer. flying_start: mato-sim spawns the robot in the
  # motion's first state, so a plan that starts moving (the canter at 1 m/s) starts at once.
  supervisor: {ramp_time: 0.5, settle_time: 0.3, flying_start: true}
EOF
if [ "$planner" = consensus ]; then
  execute_plan=(--plan-id "$plan_id")
else  # the plan file, published by mato execute (flown even when mato check fails it)
  execute_plan=(--plan "$run/plan.json" --plan-id "$plan_id" --force)
fi
"$mato" execute "${execute_plan[@]}" --timeout 120 --record "$run" --motion "$motion" \
  --controller "$label" --robot "$robot" >"$run/execute.log" 2>&1 &
execute_pid=$!
sim_duration=$(awk -v d="$duration" 'BEGIN { print d + 5.0 }')
start mato-sim "$(bin sim mato-sim)" --motion "$motion_file" --robot "$robot_yaml" --clock lockstep \
  --spawn standing --duration "$sim_duration" --log "$run/sim.csv" --log-level warn \
  --estop-file "$run/mato-sim.estop"
# mato-sim starts disarmed, as the gateway does: the operator arms it (lock-step: nothing steps
# before mato-mpc commands). This run's own e-stop latch, so that a demo never inherits another's.
"$mato" arm --reason "deploy/mato-dev demo" --timeout 60 >"$run/arm.log" 2>&1 ||
  { echo "demo: mato arm failed: $(tail -n 2 "$run/arm.log")"; stop_all; exit 1; }
start mato-mpc "$(bin mpc mato-mpc)" --config "$run/mato-mpc.yaml" --log-level warn
sim_pid=${pids[-2]}
# mato-sim ends by itself after its sim duration; the rest is stopped below.
timeout 240 tail --pid="$sim_pid" -f /dev/null || echo "demo: mato-sim did not finish within 240 s"
execute_status=0
wait "$execute_pid" || execute_status=$?
sed 's/^/   /' "$run/execute.log" | grep -v '^ *$' | tail -n 2
echo "-- stopping every service (SIGTERM)"
stopped=0
stop_all || stopped=1
[ $stopped -eq 0 ] && echo "   all exited cleanly"

echo "-- report: mato report ($store)"
"$mato" report --store "$store" --out "$run/report" >"$run/report.log" 2>&1 || { tail -n 5 "$run/report.log"; exit 1; }
flight=$(grep "^FLIGHT motion=$motion controller=$label " "$run/report.log" | tail -1 || true)
value() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$flight"; }
fields="yaw_deg planned_yaw_deg yaw_err xy_err min_up min_height end_speed end_omega after_end"
if [ $execute_status -ne 0 ] || [ -z "$flight" ]; then
  echo "   the plan was not executed (mato execute: $(tail -n 1 "$run/execute.log"))"
  verdict=fail
  summary=""
  for f in $fields; do summary="$summary $f=nan"; done
else
  verdict=$(value verdict)
  summary=""
  for f in $fields; do summary="$summary $f=$(value "$f")"; done
  printf '   yaw %s deg (planned %s deg, final error %s deg), base xy %s m off the plan at the end\n' \
    "$(value yaw_deg)" "$(value planned_yaw_deg)" "$(value yaw_err)" "$(value xy_err)"
  printf '   whole log (%s s past the plan): min up-axis z %s (at plan time %s s), base >= %s m after the plan, end |v| %s m/s, |omega| %s rad/s\n' \
    "$(value after_end)" "$(value min_up)" "$(value min_up_t)" "$(value min_height)" "$(value end_speed)" "$(value end_omega)"
  printf '   worst tracking errors: yaw %s deg, CoM %s m, angular momentum %s kg m^2/s\n' \
    "$(value max_yaw_error_deg)" "$(value max_com_error_m)" "$(value max_am_error)"
  failure=$(sed -n 's/.* failure="\(.*\)"$/\1/p' <<<"$flight")
  if [ "$verdict" = pass ]; then echo "   verdict: pass"; else echo "   verdict: fail ($failure)"; fi
fi
echo "   figures (PNG + SVG): $(cd "$run/report" && ls flight_"$motion.$label"_*.svg 2>/dev/null | tr '\n' ' ')"
echo "   page: $run/report/index.html; demo took $(elapsed) s"
echo "RESULT motion=$motion controller=$label verdict=$verdict${summary} plan_s=$plan_s cen_s=$cen_s wbd_s=$wbd_s res_com=$res_com res_ee=$res_ee res_am=$res_am"
[ "$verdict" = pass ] && [ $stopped -eq 0 ]
