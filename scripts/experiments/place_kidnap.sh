#!/usr/bin/env bash
# Kidnapped robot in the office: the three methods track from the start pose, the robot is teleported at 40 s
# (scenarios/office_{pf,mixture,c2f}_kidnap.yaml); place_summary.py --event 40 gives the time and the updates
# from the kidnap until the estimate stays within 0.5 m, per method and seed.
# Usage: scripts/experiments/place_kidnap.sh [--seeds 1-20] [--out DIR] [--jobs N] [--methods pf,mixture,c2f]
set -euo pipefail
cd "$(dirname "$0")/../.."
S=${SIMLOC:-build/release/simloc}
SEEDS=1-20
JOBS=1
NICE=${NICE:-10}
OUT=build/experiments/place_kidnap
METHODS=pf,mixture,c2f
VARIANT=
while [ $# -gt 0 ]; do
  case $1 in
    --seeds) SEEDS=$2; shift 2 ;;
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
  cmd=(nice -n "$NICE" "$S" run "scenarios/office_${m}_kidnap.yaml" --seed "$s" --out "$d" --quiet --force)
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
python3 scripts/experiments/place_summary.py "$OUT" --methods "$METHODS" --event 40 | tee "$OUT/summary.md"
