#!/usr/bin/env bash
# `simloc sweep --force` (issue 14 item 2): a used --out folder that is not this sweep's is refused without
# --force (exit 2, the folder untouched); with --force it is cleared first (the stray file is gone) and the sweep
# runs from nothing; another sweep's folder likewise. The sweep is one 2-second office run.
# Usage: sweep_force_test.sh SIMLOC
set -uo pipefail
simloc="$1"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/simloc_sweep_force.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cat >"$tmp/tiny.yaml" <<'YAML'
name: force_tiny
scenarios: [office_tracking_fast]
configurations:
  - {name: tiny, set: {duration_s: 2, localizer.particles: 100}}
seeds: 1
timeout_s: 600
metrics:
  position_error_mean_m: position_error_m.mean
YAML
sed 's/name: force_tiny/name: force_other/' "$tmp/tiny.yaml" >"$tmp/other.yaml"

echo "== a used folder without --force is refused"
mkdir -p "$tmp/out" && echo stray >"$tmp/out/stray.txt"
"$simloc" sweep "$tmp/tiny.yaml" --out "$tmp/out" --quiet >"$tmp/a.out" 2>&1
code=$?
cat "$tmp/a.out"
[[ $code -eq 2 ]] || fail "used folder: exit $code, want 2"
[[ -f "$tmp/out/stray.txt" ]] || fail "the refused folder was changed"
[[ ! -e "$tmp/out/manifest.json" ]] || fail "the refused sweep wrote a manifest"

echo "== with --force it is cleared and the sweep runs"
"$simloc" sweep "$tmp/tiny.yaml" --out "$tmp/out" --force --quiet >"$tmp/b.out" 2>&1
code=$?
cat "$tmp/b.out"
[[ $code -le 1 ]] || fail "forced sweep exited $code"
[[ ! -e "$tmp/out/stray.txt" ]] || fail "--force left the stray file"
[[ -s "$tmp/out/results.csv" && -s "$tmp/out/manifest.json" ]] || fail "the forced sweep wrote no results"

echo "== another sweep's folder: refused, then cleared with --force"
"$simloc" sweep "$tmp/other.yaml" --out "$tmp/out" --quiet >"$tmp/c.out" 2>&1
code=$?
[[ $code -eq 2 ]] || fail "another sweep's folder: exit $code, want 2"
"$simloc" sweep "$tmp/other.yaml" --out "$tmp/out" --force --quiet >"$tmp/d.out" 2>&1
code=$?
cat "$tmp/d.out"
[[ $code -le 1 ]] || fail "forced sweep into another sweep's folder exited $code"
grep -q "force_other" "$tmp/out/sweep.yaml" || fail "the folder does not hold the new sweep"
echo "PASS"
