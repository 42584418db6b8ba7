#!/usr/bin/env bash
# Kidnapping, 10 seeds on the office and the campus (issue 14, Must show 2; docs/reliability.md, "Kidnapping"):
# runs scenarios/sweeps/kidnap_{office,campus}.yaml (resumable; --force to start again) and prints one row per
# seed, failing seeds included, then the successes.
# Usage: scripts/experiments/kidnap_table.sh [OUT_DIR=runs/kidnap] [JOBS=1] [SWEEP_ARGS...]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
out="${1:-runs/kidnap}"
jobs="${2:-1}"
shift $(( $# > 2 ? 2 : $# ))
simloc="${SIMLOC:-$root/build/release/simloc}"
for w in office campus; do
  nice -n 10 "$simloc" sweep "$root/scenarios/sweeps/kidnap_$w.yaml" --out "$out/$w" --jobs "$jobs" --quiet "$@" || true
done
python3 - "$out" <<'PY'
import csv, sys
from pathlib import Path
out = Path(sys.argv[1])
print('| world | seed | outcome | lost after [s] | within 1 m after [s] | tracking after [s] | error after [m] | odometry error after [m] |')
print('|---|---|---|---|---|---|---|---|')
def f(v, nd=2):
    if v in (None, ''): return '-'
    x = float(v)
    return 'never' if x < 0 else f'{x:.{nd}f}'
for w in ['office', 'campus']:
    p = out / w / 'results.csv'
    if not p.exists():
        print(f'| {w} | (no results) | | | | | | |'); continue
    rows = list(csv.DictReader(open(p)))
    for r in rows:
        print(f"| {w} | {r['seed']} | {r['outcome']} | {f(r.get('lost_after_s'))} | {f(r.get('recovered_after_s'))} "
              f"| {f(r.get('tracking_after_s'))} | {f(r.get('error_after_m'), 3)} | {f(r.get('odometry_error_after_m'), 3)} |")
    ok = sum(r['outcome'] == 'success' for r in rows)
    print(f'| {w} | **{ok} of {len(rows)} succeeded** | | | | | | |')
PY
