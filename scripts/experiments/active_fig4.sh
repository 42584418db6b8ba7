#!/usr/bin/env bash
# Fig. 4 of the active-MCL paper, a thin wrapper: runs the sweeps (SWEEP_FILE and its _active twin, into OUT/passive and OUT/active; resumable),
# then adds what the sweep does not compute: the steps until R >= 0.9 and the area under R per seed with Welch
# t-tests, R per resampling step (mean, min-max band) and the chosen-tilt histogram (OUT/fig4_summary.md/.json,
# fig4.png, fig4_hist.png, fig4_hist_global.png: the tilts chosen before R >= 0.9). Tilt sign: positive tilts the beam plane down.
#   scripts/experiments/active_fig4.sh [SWEEP_FILE] [OUT]
# Full size: active_fig4.yaml (100,000 particles, 20 seeds) and active_fig4_500k.yaml (500,000, 5 seeds).
# Reduced (default; docs/active.md): scenarios/sweeps/active_fig4_fast.yaml into runs/sweeps/active_fig4_fast.
set -uo pipefail
cd "$(dirname "$0")/../.."
sweep="${1:-scenarios/sweeps/active_fig4_fast.yaml}"
out="${2:-runs/sweeps/$(basename "$sweep" .yaml)}"
source scripts/experiments/active_sweeps.sh
run_active_sweeps "$sweep" "$out"
/usr/bin/python3 scripts/experiments/active_summary.py fig4 "$out" --map "${MAP_LABEL:-exact geometry MLS}"
