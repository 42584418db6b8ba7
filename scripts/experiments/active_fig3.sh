#!/usr/bin/env bash
# Fig. 3 of the active-MCL paper: tracking error against the laser tilt, passive at fixed tilts and active, on the
# campus loop with 1,000 particles, and the histogram of the tilts the active policy chose.
# Full size (the issue's): scripts/experiments/active_fig3.sh --seeds 1-10 --out runs/active_fig3
#   (9 passive tilts -15..+15 deg and active, 10 seeds each: 100 runs of campus_tracking, 720 s simulated each).
# Map from scans (what the paper had): build it once, then pass it:
#   build/release/simloc map build campus --kind mls --source scans --scenario campus_loop --out runs/campus_scans.slmap
#   scripts/experiments/active_fig3.sh --map-file runs/campus_scans.slmap --out runs/active_fig3_scans
# Reduced (what docs/active.md reports): --base campus_tracking_fast --seeds 1-3 --tilts "-15 -5 0 5 15".
# Output: OUT/<config>/seed_N/ (every run), OUT/summary.md and OUT/summary.json (every seed, mean, sd, 95 % CI),
# OUT/fig3.png (error against tilt, active as a line across) and OUT/fig3_hist.png (chosen tilts).
set -uo pipefail
cd "$(dirname "$0")/../.."
source scripts/experiments/active_lib.sh

seeds="1-10"
tilts="-15 -10 -5 -3 0 3 5 10 15"
base="campus_tracking"
active_base=""
map_file=""
out="runs/active_fig3"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --tilts) tilts="$2"; shift 2 ;;
    --base) base="$2"; shift 2 ;;
    --map-file) map_file="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "usage: $0 [--seeds 1-10] [--tilts \"-15 ... 15\"] [--base campus_tracking] [--map-file F] [--out DIR]" >&2; exit 2 ;;
  esac
done
active_base="scenarios/${base/campus_/campus_active_}.yaml"
mkdir -p "$out/scenarios"
seed_list=$(expand_seeds "$seeds")
for t in $tilts; do
  name="passive_tilt_${t}"
  make_variant "scenarios/$base.yaml" "$out/scenarios/$name.yaml" "$name" "{kind: passive, tilt_deg: $t}" "$map_file"
  run_seeds "$out/scenarios/$name.yaml" "$out/$name" $seed_list || exit 2
done
make_variant "$active_base" "$out/scenarios/active.yaml" "active" "{kind: active, gain: fast}" "$map_file"
run_seeds "$out/scenarios/active.yaml" "$out/active" $seed_list || exit 2
"$PYTHON" scripts/experiments/active_summary.py fig3 "$out" --map "${map_file:-exact geometry MLS}"
