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
# One run per (method, seed), JOBS at a time; every run's command goes to DIR/command.
run_one() {
  m=$1 s=$2
  d="$OUT/$m/seed_$s"
  mkdir -p "$d"
  cmd=(nice -n "$NICE" "$S" run "scenarios/office_${m}_global$VARIANT.yaml" --seed "$s" --out "$d" --quiet --force)
  echo "${cmd[*]}" > "$d/command"
  "${cmd[@]}"
  echo $? > "$d/exit_code"
  echo "$m seed $s: exit $(cat "$d/exit_code")"
}
export -f run_one
export S OUT NICE VARIANT
for m in ${METHODS//,/ }; do
  for s in $(seq "$from" "$to"); do echo "$m $s"; done
done | xargs -P "$JOBS" -L 1 bash -c 'run_one $0 $1'
python3 scripts/experiments/place_summary.py "$OUT" --methods "$METHODS" | tee "$OUT/summary.md"
gnuplot -e "set terminal pngcairo size 900,500; set output '$OUT/global.png'; set xlabel 'time [s]'; \
  set ylabel 'position error [m] (mean and 1 sd over seeds)'; set yrange [0:*]; \
  plot for [i=0:2] '$OUT/series.dat' using 1:(column(2+2*i)-column(3+2*i)):(column(2+2*i)+column(3+2*i)) with filledcurves fs transparent solid 0.15 notitle, \
       for [i=0:2] '$OUT/series.dat' using 1:(column(2+2*i)) with lines lw 2 title word('${METHODS//,/ }',i+1)" 2>/dev/null || true
