#!/usr/bin/env bash
# Fig. 4 of the active-MCL paper: global localization on the campus, R (share of particles within 1 m of the
# truth) against the resampling step, active against passive (level laser), mean and band over seeds; a Welch
# t-test on the steps until R >= 0.9 and on the area under R, and the histogram of the chosen tilts.
# Full size (the issue's): 500,000 particles on 5 seeds and 100,000 on 20 seeds:
#   scripts/experiments/active_fig4.sh --particles 500000 --seeds 1-5 --out runs/active_fig4_500k
#   scripts/experiments/active_fig4.sh --particles 100000 --seeds 1-20 --out runs/active_fig4_100k
# Reduced (what docs/active.md reports): --base campus_global_fast --seeds 1-4 (20,000 particles, 30 x 20 m).
# Map from scans: --map-file FILE (see active_fig3.sh).
set -uo pipefail
cd "$(dirname "$0")/../.."
source scripts/experiments/active_lib.sh

seeds="1-20"
base="campus_global"
particles=""
map_file=""
out="runs/active_fig4"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --base) base="$2"; shift 2 ;;
    --particles) particles="$2"; shift 2 ;;
    --map-file) map_file="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "usage: $0 [--seeds 1-20] [--base campus_global] [--particles N] [--map-file F] [--out DIR]" >&2; exit 2 ;;
  esac
done
mkdir -p "$out/scenarios"
seed_list=$(expand_seeds "$seeds")
make_variant "scenarios/$base.yaml" "$out/scenarios/passive.yaml" "passive" "{kind: passive, tilt_deg: 0}" "$map_file" "$particles"
make_variant "scenarios/${base/campus_/campus_active_}.yaml" "$out/scenarios/active.yaml" "active" "{kind: active, gain: fast}" \
  "$map_file" "$particles"
run_seeds "$out/scenarios/passive.yaml" "$out/passive" $seed_list || exit 2
run_seeds "$out/scenarios/active.yaml" "$out/active" $seed_list || exit 2
"$PYTHON" scripts/experiments/active_summary.py fig4 "$out" --map "${map_file:-exact geometry MLS}"
