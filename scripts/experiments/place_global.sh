#!/usr/bin/env bash
# Fig. 5 of the coarse-to-fine paper in the simulated office: global localization with the plain particle filter,
# Mixture MCL and the coarse-to-fine localizer, same scenarios and seeds (scenarios/office_{pf,mixture,c2f}_global*.yaml),
# then place_summary.py: iterations until the estimate stays within 0.5 m, mean error and its standard deviation
# afterwards, success rate (Wilson interval), a permutation test against the PF, and the error-vs-time figure
# (mean and band over the seeds, global.png).
# Usage: scripts/experiments/place_global.sh [--seeds 1-20] [--fast] [--out DIR] [--methods pf,mixture,c2f] [--jobs N]
# Full size (the docs' headline): --seeds 1-20 (tuning was done on seeds 101-103, never on these).
set -euo pipefail
cd "$(dirname "$0")/../.."
S=${SIMLOC:-build/release/simloc}
SEEDS=1-20
JOBS=1
NICE=${NICE:-10}
VARIANT=
OUT=build/experiments/place_global
METHODS=pf,mixture,c2f
while [ $# -gt 0 ]; do
  case $1 in
    --seeds) SEEDS=$2; shift 2 ;;
    --fast) VARIANT=_fast; shift ;;
    --out) OUT=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --methods) METHODS=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
from=${SEEDS%-*}; to=${SEEDS#*-}
source scripts/experiments/place_runs.sh
run_place_seeds "global$VARIANT"
python3 scripts/experiments/place_summary.py "$OUT" --methods "$METHODS" | tee "$OUT/summary.md"
gnuplot -e "set terminal pngcairo size 900,500; set output '$OUT/global.png'; set xlabel 'time [s]'; \
  set ylabel 'position error [m] (mean and 1 sd over seeds)'; set yrange [0:*]; \
  plot for [i=0:2] '$OUT/series.dat' using 1:(column(2+2*i)-column(3+2*i)):(column(2+2*i)+column(3+2*i)) with filledcurves fs transparent solid 0.15 notitle, \
       for [i=0:2] '$OUT/series.dat' using 1:(column(2+2*i)) with lines lw 2 title word('${METHODS//,/ }',i+1)" 2>/dev/null || true
