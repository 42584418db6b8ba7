#!/usr/bin/env bash
# Kidnapped robot in the office: the three methods track from the start pose, the robot is teleported at 40 s
# (scenarios/office_{pf,mixture,c2f}_kidnap.yaml); place_summary.py --event 40 gives the time and the updates
# from the kidnap until the estimate stays within 0.5 m, per method and seed.
# Usage: scripts/experiments/place_kidnap.sh [--seeds 1-20] [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
S=${SIMLOC:-build/release/simloc}
SEEDS=1-20
OUT=build/experiments/place_kidnap
while [ $# -gt 0 ]; do
  case $1 in
    --seeds) SEEDS=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
from=${SEEDS%-*}; to=${SEEDS#*-}
for m in pf mixture c2f; do
  for s in $(seq "$from" "$to"); do
    d="$OUT/$m/seed_$s"
    mkdir -p "$d"
    set +e
    nice -n 10 "$S" run "scenarios/office_${m}_kidnap.yaml" --seed "$s" --out "$d" --quiet
    echo $? > "$d/exit_code"
    set -e
    echo "$m seed $s: exit $(cat "$d/exit_code")"
  done
done
python3 scripts/experiments/place_summary.py "$OUT" --event 40 | tee "$OUT/summary.md"
