#!/usr/bin/env bash
# Kidnapped robot on the campus (scenarios/campus_active_kidnap.yaml): the robot is teleported mid-run; the time
# from the teleport to `tracking` again (the localizer's own status, after it first said `lost`) and to R >= 0.9
# (ground truth), active against passive (level laser), every seed.
# Full size: scripts/experiments/active_kidnap.sh --seeds 1-10 --out runs/active_kidnap
set -uo pipefail
cd "$(dirname "$0")/../.."
source scripts/experiments/active_lib.sh

seeds="1-10"
out="runs/active_kidnap"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "usage: $0 [--seeds 1-10] [--out DIR]" >&2; exit 2 ;;
  esac
done
mkdir -p "$out/scenarios"
seed_list=$(expand_seeds "$seeds")
make_variant scenarios/campus_active_kidnap.yaml "$out/scenarios/passive.yaml" passive "{kind: passive, tilt_deg: 0}"
make_variant scenarios/campus_active_kidnap.yaml "$out/scenarios/active.yaml" active "{kind: active, gain: fast}"
run_seeds "$out/scenarios/passive.yaml" "$out/passive" $seed_list || exit 2
run_seeds "$out/scenarios/active.yaml" "$out/active" $seed_list || exit 2
"$PYTHON" scripts/experiments/active_summary.py kidnap "$out" --event-s "$(sed -n 's/.*at_s: *\([0-9.]*\).*/\1/p' scenarios/campus_active_kidnap.yaml | head -1)"
