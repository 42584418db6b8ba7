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
# The passive sweep and its _active twin (a --set cannot swap the algorithm mapping, so they are two sweeps).
for part in passive active; do
  file="$sweep"
  [[ $part == active ]] && file="${sweep%.yaml}_active.yaml"
  nice -n 10 "${SIMLOC:-build/release/simloc}" sweep "$file" --out "$out/$part" --jobs "${JOBS:-2}"
  rc=$?
  [[ $rc -eq 2 || $rc -eq 130 ]] && exit $rc  # bad input, or stopped (rerun the same command to resume)
done
/usr/bin/python3 scripts/experiments/active_summary.py fig3 "$out" --map "${MAP_LABEL:-exact geometry MLS}"
