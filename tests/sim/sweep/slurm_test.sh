#!/usr/bin/env bash
# The Slurm job-array path for real: starts a one-node Slurm cluster on this machine (scripts/slurm-local),
# submits a small sweep with `simloc sweep --slurm --submit` (an array of shards and a dependent merge job),
# waits for both, and checks that the merged results.csv and summary.json equal the same sweep run locally
# with --jobs 2. Skipped (exit 77) with the reason when Slurm cannot be started; the daemons are always stopped.
# Usage: slurm_test.sh SIMLOC SWEEP_FILE REPO_DIR
set -uo pipefail
simloc="$1" sweep="$2" repo="$3"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/simloc_slurm_test.XXXXXX")"
export SIMLOC_SLURM_DIR="$tmp/slurm-local"
export SLURM_CONF="$SIMLOC_SLURM_DIR/slurm.conf"
started=0
cleanup() {
  (( started )) && "$repo/scripts/slurm-local" stop
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

if ! "$repo/scripts/slurm-local" start >"$tmp/start.log" 2>&1; then
  cat "$tmp/start.log"
  echo "SKIP: Slurm could not be started on this machine (see above)"
  exit 77
fi
started=1
cat "$tmp/start.log"
sinfo

echo "== submit"
"$simloc" sweep "$sweep" --out "$tmp/cluster" --slurm --array-size 3 --time 00:30:00 --submit | tee "$tmp/submit.out"
[[ ${PIPESTATUS[0]} -eq 0 ]] || fail "submission failed"
merge_id=$(sed -n 's/.*and merge job \([0-9]*\).*/\1/p' "$tmp/submit.out")
[[ -n "$merge_id" ]] || fail "no merge job id"
squeue
for _ in $(seq 1800); do
  [[ -z "$(squeue -h 2>/dev/null)" ]] && break
  sleep 1
done
[[ -z "$(squeue -h)" ]] && echo "== jobs done" || fail "jobs still queued after 30 min: $(squeue)"
for f in "$tmp/cluster/slurm/"*.log; do echo "--- $(basename "$f")"; tail -5 "$f"; done
[[ -s "$tmp/cluster/summary.json" ]] || fail "no merged summary.json"

echo "== the same sweep locally with --jobs 2"
"$simloc" sweep "$sweep" --out "$tmp/local" --jobs 2 --quiet
[[ $? -le 1 ]] || fail "local sweep"
cmp "$tmp/local/results.csv" "$tmp/cluster/results.csv" || fail "results.csv of the cluster differs from the local one"
cmp "$tmp/local/summary.json" "$tmp/cluster/summary.json" || fail "summary.json of the cluster differs from the local one"
cat "$tmp/cluster/results.csv"
echo "PASS: the Slurm job array's merged results equal the local --jobs 2 run"
