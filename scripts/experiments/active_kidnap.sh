#!/usr/bin/env bash
# Kidnapped robot on the campus, a thin wrapper: runs scenarios/sweeps/active_kidnap.yaml and active_kidnap_active.yaml (the robot teleported
# at 60 s; passive level laser against active), then the time from the teleport to `tracking` again and to
# R >= 0.9 per seed with a Welch t-test (OUT/kidnap_summary.md/.json).
#   scripts/experiments/active_kidnap.sh [SWEEP_FILE] [OUT]
set -uo pipefail
cd "$(dirname "$0")/../.."
sweep="${1:-scenarios/sweeps/active_kidnap.yaml}"
out="${2:-runs/sweeps/$(basename "$sweep" .yaml)}"
source scripts/experiments/active_sweeps.sh
run_active_sweeps "$sweep" "$out"
/usr/bin/python3 scripts/experiments/active_summary.py kidnap "$out" \
  --event-s "$(sed -n 's/.*at_s: *\([0-9.]*\).*/\1/p' scenarios/campus_active_kidnap.yaml | head -1)"
