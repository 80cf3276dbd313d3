#!/usr/bin/env bash
# The end-to-end demo, called by `deploy/mato-dev demo` after the build.
# It runs what is built and says plainly what is not built yet.
set -euo pipefail
build_dir=$1
shift || true
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

echo "mato demo: 180-degree twisting jump (Mini Cheetah)"
echo "not built yet: planner services (mato-cen, mato-wbd), mato-mpc, mato-sim;"
echo "the demo will run the full twisting jump once they land."
