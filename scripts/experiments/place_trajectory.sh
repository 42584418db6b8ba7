#!/usr/bin/env bash
# The trajectory figure like the paper's Fig. 6: one coarse-to-fine global run (office_c2f_global, seed 1 by
# default), the estimate against the ground truth in the x-y plane, the poses where pointed particles were
# injected marked. --fast: the 40 s variant office_c2f_global_fast.
# Usage: scripts/experiments/place_trajectory.sh [--seed N] [--out DIR] [--fast]
set -euo pipefail
cd "$(dirname "$0")/../.."
S=${SIMLOC:-build/release/simloc}
SEED=1
OUT=build/experiments/place_trajectory
VARIANT=
while [ $# -gt 0 ]; do
  case $1 in
    --seed) SEED=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --fast) VARIANT=_fast; shift ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$OUT"
set +e
echo "nice -n 10 $S run scenarios/office_c2f_global$VARIANT.yaml --seed $SEED --out $OUT --quiet" > "$OUT/command"
nice -n 10 "$S" run "scenarios/office_c2f_global$VARIANT.yaml" --seed "$SEED" --out "$OUT" --quiet --force
set -e
# Injection times from metrics.json -> the estimate's pose at those times.
python3 - "$OUT" <<'PY'
import json, os, sys
out = sys.argv[1]
m = json.load(open(os.path.join(out, "metrics.json")))
times = [u["stamp_s"] for u in m.get("per_update", []) if u.get("injected", 0) > 0]
est = [tuple(map(float, l.split()[:3])) for l in open(os.path.join(out, "estimate.tum")) if not l.startswith("#")]
with open(os.path.join(out, "injections.dat"), "w") as f:
    f.write("# t x y (estimate at the first update that weighed injected particles)\n")
    for t in times:
        best = min(est, key=lambda e: abs(e[0] - t))
        f.write(f"{t:.3f} {best[1]:.3f} {best[2]:.3f}\n")
print(f"{len(times)} injections")
PY
gnuplot -e "set terminal pngcairo size 900,600; set output '$OUT/trajectory.png'; set size ratio -1; \
  set xlabel 'x [m]'; set ylabel 'y [m]'; set xrange [0:15.3]; set yrange [0:9.5]; \
  plot '$OUT/groundtruth.tum' using 2:3 with lines lw 2 title 'ground truth', \
       '$OUT/estimate.tum' using 2:3 with points pt 7 ps 0.3 title 'estimate', \
       '$OUT/injections.dat' using 2:3 with points pt 6 ps 2 lw 2 title 'pointed particles injected'"
echo "$OUT/trajectory.png"
