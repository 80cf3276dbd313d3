#!/usr/bin/env bash
# The end-to-end demo, called by `deploy/mato-dev demo` after the build.
# It runs what is built, as separate processes over DDS on the loopback profile, and says
# plainly what is not built yet. Usage: demo.sh BUILD_DIR [--motion FILE]
set -euo pipefail
build_dir=$1
shift || true
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
motion=$repo/deploy/motions/twisting_jump.yaml
while [ $# -gt 0 ]; do
  case "$1" in
    --motion) motion=$2; shift 2 ;;
    *) echo "demo: unknown option $1" >&2; exit 2 ;;
  esac
done

export CYCLONEDDS_URI=file://$repo/deploy/dds/loopback.xml
export MATO_DOMAIN_ID=${MATO_DOMAIN_ID:-42}
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

bin() { echo "$build_dir/services/$1/$2"; }
have() { [ -x "$(bin "$1" "$2")" ]; }

echo "== mato demo: $(basename "$motion" .yaml) on the loopback DDS profile, domain $MATO_DOMAIN_ID"

echo "-- robot model (mato model)"
"$(bin cli mato)" model "$repo/deploy/robots/mini_cheetah.urdf" \
  --robot "$repo/deploy/robots/mini_cheetah.yaml" > "$work/model.txt"
head -n 4 "$work/model.txt"

if have mpc mato-mpc; then
  echo "-- mato-sim + mato-mpc: the robot is dropped from 0.1 m and held standing for 3 s"
  "$(bin sim mato-sim)" --motion "$motion" --spawn air --drop-height 0.1 --duration 3 \
    --log "$work/sim.csv" --log-level warn > "$work/sim.out" 2>&1 &
  pids+=($!)
  robot=$(sed -n 's/^robot: *\([a-z0-9_]*\).*/\1/p' "$motion")
  "$(bin mpc mato-mpc)" --robot "$repo/deploy/robots/$robot.yaml" --log-level warn \
    > "$work/mpc.out" 2>&1 &
  pids+=($!)
  wait "${pids[0]}" || true
  tail -n 1 "$work/sim.out"
  # Final base height from the full-rate log.
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "base_z") z = i; next }
           { last = $z } END { if (z) printf "final base height %.3f m (standing pose 0.29 m)\n", last }' \
    "$work/sim.csv"
else
  echo "-- mato-sim alone (no controller built yet): 1 s of the robot standing, motors time out to damping"
  "$(bin sim mato-sim)" --motion "$motion" --duration 1 --log-level warn 2>&1 | tail -n 1
fi

if have gateway mato-gateway; then
  echo "-- mato-gateway on the emulated spine (ODE behind the same SPI bytes), no commands: legs stay disabled"
  "$(bin gateway mato-gateway)" --spine emulated --duration 1 > "$work/gateway.out" 2>&1 || true
  grep -E "mode|stopped after" "$work/gateway.out" || tail -n 2 "$work/gateway.out"
fi

echo
echo "not built yet: the offline planner (common/consensus, mato-cen, mato-wbd, 'mato plan'),"
echo "so the twisting jump itself cannot run end to end; the demo will once they land."
