#!/usr/bin/env bash
# Fails when a Table I motion's consensus residuals (the row `mato plan` printed into
# PLAN_TXT) rise above the bounds recorded for it in BOUNDS (table_one_bounds.txt).
# Usage: check_table_one.sh BOUNDS MOTION PLAN_TXT
set -euo pipefail
bounds=$1 motion=$2 plan_txt=$3
[[ -r $plan_txt ]] || { echo "no plan output at $plan_txt: did plan_check_$motion run?" >&2; exit 1; }
bound=$(awk -v m="$motion" '$1 == m { print $2, $3, $4, $5, $6 }' "$bounds")
[[ -n $bound ]] || { echo "no bounds for '$motion' in $bounds" >&2; exit 1; }
# The row: motion, planner (two words for "alternating xN"), CEN s, WBD s, CoM, EE, AM, rot, I,
# status.
row=$(awk -v m="$motion" '$1 == m && $NF == "done" { print $(NF-5), $(NF-4), $(NF-3), $(NF-2), $(NF-1) }' "$plan_txt")
[[ -n $row ]] || { echo "'$motion' has no finished plan in $plan_txt" >&2; exit 1; }
read -r com ee am rot inertia <<<"$row"
read -r bcom bee bam brot binertia <<<"$bound"
[[ -n $binertia ]] || { echo "no inertia bound for '$motion' in $bounds" >&2; exit 1; }
echo "$motion: CoM $com (<= $bcom) m, EE $ee (<= $bee) m, AM $am (<= $bam) kg m^2/s, orientation $rot (<= $brot) rad, inertia $inertia (<= $binertia) kg m^2"
# A residual that is not a number (e.g. "-" or nan) fails: it was not measured.
awk -v a="$com $ee $am $rot $inertia" -v b="$bcom $bee $bam $brot $binertia" 'BEGIN {
  split(a, x, " "); split(b, y, " "); split("CoM EE AM orientation inertia", name, " "); bad = 0
  for (i = 1; i <= 5; ++i) {
    if (x[i] !~ /^[0-9.eE+-]+$/) { printf "%s residual %s is not a number\n", name[i], x[i]; bad = 1 }
    else if (x[i] + 0 > y[i] + 0) { printf "%s residual %s above its bound %s\n", name[i], x[i], y[i]; bad = 1 }
  }
  exit bad }'
