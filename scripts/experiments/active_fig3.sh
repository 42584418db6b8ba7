#!/usr/bin/env bash
# Fig. 3 of the active-MCL paper, a thin wrapper: runs the sweeps (SWEEP_FILE and its _active twin, into OUT/passive and OUT/active; resumable),
# then adds the Fig. 3 view of it (error against tilt with 95 % CI bars and the active line, the chosen-tilt
# histogram, Welch active vs the best passive) to OUT as fig3_summary.md/.json, fig3.png, fig3_hist.png.
# Tilt sign: positive tilts the beam plane down.
#   scripts/experiments/active_fig3.sh [SWEEP_FILE] [OUT]
# Full size: scripts/experiments/active_fig3.sh scenarios/sweeps/active_fig3.yaml runs/sweeps/active_fig3
# Reduced (default; docs/active.md): scenarios/sweeps/active_fig3_fast.yaml into runs/sweeps/active_fig3_fast.
set -uo pipefail
cd "$(dirname "$0")/../.."
sweep="${1:-scenarios/sweeps/active_fig3_fast.yaml}"
out="${2:-runs/sweeps/$(basename "$sweep" .yaml)}"
source scripts/experiments/active_sweeps.sh
run_active_sweeps "$sweep" "$out"
/usr/bin/python3 scripts/experiments/active_summary.py fig3 "$out" --map "${MAP_LABEL:-exact geometry MLS}"
