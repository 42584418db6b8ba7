#!/usr/bin/env bash
# Kidnapped robot in the office: the three methods track from the start pose, the robot is teleported at 40 s
# (scenarios/office_{pf,mixture,c2f}_kidnap.yaml); place_summary.py --event 40 gives the time and the updates
# from the kidnap until the estimate stays within 0.5 m, per method and seed.
# Usage: scripts/experiments/place_kidnap.sh [--seeds 1-20] [--out DIR] [--jobs N] [--methods pf,mixture,c2f]
set -euo pipefail
cd "$(dirname "$0")/../.."
S=${SIMLOC:-build/release/simloc}
SEEDS=1-20
JOBS=1
NICE=${NICE:-10}
OUT=build/experiments/place_kidnap
METHODS=pf,mixture,c2f
VARIANT=
while [ $# -gt 0 ]; do
  case $1 in
    --seeds) SEEDS=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --methods) METHODS=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
from=${SEEDS%-*}; to=${SEEDS#*-}
source scripts/experiments/place_runs.sh
run_place_seeds "kidnap"
python3 scripts/experiments/place_summary.py "$OUT" --methods "$METHODS" --event 40 | tee "$OUT/summary.md"
