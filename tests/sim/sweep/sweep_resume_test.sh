#!/usr/bin/env bash
# End-to-end test of `simloc sweep` on a real sweep file: an uninterrupted run with --jobs 2 gives results.csv,
# summary.json (with the Welch t-test) and report.md with PNG plots; a second sweep into another folder is
# killed (SIGKILL) after K runs were recorded, rerun with the same command, finishes without redoing the
# recorded runs (their records unchanged, the log says so), and its results.csv and summary.json equal the
# uninterrupted run's byte for byte; no `simloc run` of the killed sweep outlives it; a different sweep file is
# refused in that folder (exit 2).
# Usage: sweep_resume_test.sh SIMLOC SWEEP_FILE KILL_AFTER_RUNS
set -uo pipefail
simloc="$1" sweep="$2" kill_after="$3"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/simloc_sweep_resume.XXXXXX")"
bg=""
cleanup() { [[ -n "$bg" ]] && kill -KILL "$bg" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

echo "== uninterrupted run"
"$simloc" sweep "$sweep" --out "$tmp/a" --jobs 2 >"$tmp/a.out" 2>&1
code=$?
cat "$tmp/a.out"
[[ $code -le 1 ]] || fail "uninterrupted sweep exited $code"
for f in results.csv summary.json report.md manifest.json; do [[ -s "$tmp/a/$f" ]] || fail "no $f"; done
grep -q '"welch_t_test"' "$tmp/a/summary.json" || fail "summary.json has no Welch t-test"
grep -q '"mann_whitney_u"' "$tmp/a/summary.json" || fail "summary.json has no Mann-Whitney test"
ls "$tmp/a/plots/"*.png >/dev/null 2>&1 || fail "no PNG plot"
grep -q '](plots/.*\.png)' "$tmp/a/report.md" || fail "report.md shows no plot"
total=$(ls "$tmp/a/records" | wc -l)

echo "== run killed after $kill_after recorded runs"
"$simloc" sweep "$sweep" --out "$tmp/b" --jobs 2 >"$tmp/b1.out" 2>&1 &
bg=$!
for _ in $(seq 6000); do
  n=$(ls "$tmp/b/records" 2>/dev/null | wc -l)
  (( n >= kill_after )) && break
  kill -0 "$bg" 2>/dev/null || break
  sleep 0.1
done
kill -KILL "$bg" 2>/dev/null
wait "$bg" 2>/dev/null
bg=""
done_before=$(ls "$tmp/b/records" | wc -l)
(( done_before >= kill_after && done_before < total )) || fail "killed with $done_before of $total runs recorded"
sleep 1
if pgrep -f -- "--out $tmp/b/runs/" >/dev/null; then fail "a simloc run of the killed sweep is still running"; fi
(cd "$tmp/b/records" && md5sum *.json) >"$tmp/before.md5"

echo "== resumed"
"$simloc" sweep "$sweep" --out "$tmp/b" --jobs 2 >"$tmp/b2.out" 2>&1
code=$?
cat "$tmp/b2.out"
[[ $code -le 1 ]] || fail "resumed sweep exited $code"
grep -q ", $done_before already done, $((total - done_before)) to run" "$tmp/b2.out" || fail "the resumed run did not skip the $done_before finished runs"
(cd "$tmp/b/records" && md5sum --quiet -c "$tmp/before.md5") || fail "a finished run was redone"
cmp "$tmp/a/results.csv" "$tmp/b/results.csv" || fail "results.csv differs from the uninterrupted run's"
cmp "$tmp/a/summary.json" "$tmp/b/summary.json" || fail "summary.json differs from the uninterrupted run's"

echo "== another sweep file in the same folder is refused"
cp "$sweep" "$tmp/other.yaml"
echo "# changed" >>"$tmp/other.yaml"
"$simloc" sweep "$tmp/other.yaml" --out "$tmp/b" >"$tmp/c.out" 2>&1
code=$?
cat "$tmp/c.out"
[[ $code -eq 2 ]] || fail "another sweep's folder: exit $code, want 2"
grep -q "another sweep file" "$tmp/c.out" || fail "the refusal does not say why"

echo "PASS: $total runs; killed after $done_before, resumed, results equal"
