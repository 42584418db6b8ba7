#!/usr/bin/env bash
# `simloc sweep --shard I/N` and `simloc sweep merge`: three shards of a sweep, merged, equal the whole sweep
# run at once (results.csv and summary.json byte for byte); a missing shard leaves its runs reported missing
# (exit 1); `--slurm` without --submit writes an array script and a merge script.
# Usage: sweep_shard_test.sh SIMLOC SWEEP_FILE WHOLE_DIR_OR_EMPTY
set -uo pipefail
simloc="$1" sweep="$2"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/simloc_sweep_shard.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$simloc" sweep "$sweep" --out "$tmp/whole" --jobs 2 --quiet || [[ $? -le 1 ]] || fail "whole sweep"
for i in 0 1 2; do
  "$simloc" sweep "$sweep" --out "$tmp/shards/$i" --shard "$i/3" --quiet
  [[ $? -le 1 ]] || fail "shard $i"
done
"$simloc" sweep merge "$tmp/shards/0" "$tmp/shards/1" "$tmp/shards/2" --out "$tmp/merged"
[[ $? -le 1 ]] || fail "merge"
cmp "$tmp/whole/results.csv" "$tmp/merged/results.csv" || fail "merged results.csv differs"
cmp "$tmp/whole/summary.json" "$tmp/merged/summary.json" || fail "merged summary.json differs"
"$simloc" sweep merge "$tmp/shards/0" "$tmp/shards/2" --out "$tmp/partial" >"$tmp/partial.out" 2>&1
code=$?
[[ $code -eq 1 ]] || fail "a merge with a shard missing exited $code, want 1"
grep -q "MISSING" "$tmp/partial.out" || fail "the missing runs are not reported"
"$simloc" sweep "$sweep" --out "$tmp/slurm" --slurm --array-size 3 --partition debug --time 00:30:00 || fail "--slurm"
grep -q -- "--array=0-2" "$tmp/slurm/slurm/array.sbatch" || fail "no --array=0-2"
grep -q -- "--shard \"\$i\"/3" "$tmp/slurm/slurm/array.sbatch" || fail "no --shard in the array script"
grep -q "sweep merge" "$tmp/slurm/slurm/merge.sbatch" || fail "no merge script"
echo "PASS: 3 shards merged equal the whole sweep"
