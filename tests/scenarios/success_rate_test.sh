#!/usr/bin/env bash
# Tests of success_rate.sh with a fake runner that fails chosen seeds: the count, the Wilson interval, the bound
# (pass at it, fail one below), errors that are not outcomes, and the seed-list syntax.
set -uo pipefail
script="$(dirname "$0")/success_rate.sh"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/simloc_success_rate_test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

# fake SEED: exits 1 for the seeds in $tmp/fail, 3 for those in $tmp/crash, else 0; logs the seed it ran.
cat >"$tmp/fake" <<'FAKE'
#!/usr/bin/env bash
dir="$(dirname "$0")"
echo "$1" >>"$dir/ran"
grep -qx "$1" "$dir/crash" 2>/dev/null && exit 3
grep -qx "$1" "$dir/fail" 2>/dev/null && exit 1
exit 0
FAKE
chmod +x "$tmp/fake"

errors=0
check() {  # check DESCRIPTION EXPECTED_EXIT EXPECTED_OUTPUT_REGEX -- ARGS...
  local what="$1" want_code="$2" want_text="$3"
  shift 4
  rm -f "$tmp/ran"
  local out code
  out="$("$script" "$@" 2>&1)"
  code=$?
  if [[ $code -ne $want_code ]]; then
    echo "FAIL $what: exit $code, want $want_code"; echo "$out"; errors=$((errors + 1)); return
  fi
  if ! grep -Eq -- "$want_text" <<<"$out"; then
    echo "FAIL $what: output does not match /$want_text/"; echo "$out"; errors=$((errors + 1)); return
  fi
  echo "ok   $what"
}

printf '3\n7\n' >"$tmp/fail"
check "8 of 10 with bound 8 passes, Wilson [49.0, 94.3]" 0 \
  'exp: 8 of 10 seeds succeeded \(80\.0 %\), Wilson 95 % interval \[49\.0 %, 94\.3 %\]; bound: at least 8' \
  -- exp 1-10 8 -- "$tmp/fake" @SEED@
[[ "$(tr '\n' ' ' <"$tmp/ran")" == "1 2 3 4 5 6 7 8 9 10 " ]] || { echo "FAIL every seed once, in order"; errors=$((errors + 1)); }
check "each seed's outcome is printed" 0 'exp seed 7: FAILED' -- exp 1-10 8 -- "$tmp/fake" @SEED@
check "the failed seeds are listed" 0 'exp: failed seeds: 3 7' -- exp 1-10 8 -- "$tmp/fake" @SEED@
check "8 of 10 with bound 9 fails" 1 'exp: FAIL: 8 < 9' -- exp 1-10 9 -- "$tmp/fake" @SEED@
printf '14\n' >"$tmp/fail"
check "14 of 15, Wilson [70.2, 98.8]" 0 '14 of 15 seeds succeeded \(93\.3 %\), Wilson 95 % interval \[70\.2 %, 98\.8 %\]' \
  -- exp 1-15 11 -- "$tmp/fake" @SEED@
: >"$tmp/fail"
check "all succeed: interval ends at 100" 0 '2 of 2 seeds succeeded \(100\.0 %\), Wilson 95 % interval \[34\.2 %, 100\.0 %\]' \
  -- exp 1,2 2 -- "$tmp/fake" @SEED@
printf '1\n2\n' >"$tmp/fail"
check "none succeed: interval starts at 0" 1 '0 of 2 seeds succeeded \(0\.0 %\), Wilson 95 % interval \[0\.0 %, 65\.8 %\]' \
  -- exp 1-2 1 -- "$tmp/fake" @SEED@
: >"$tmp/fail"
printf '5\n' >"$tmp/crash"
check "a crash is an error, not a failed seed" 2 'ERROR: seeds 5 did not run' -- exp 4-6 0 -- "$tmp/fake" @SEED@
: >"$tmp/crash"
check "lists and ranges mix" 0 '6 of 6 seeds' -- exp 1-3,7,11-12 6 -- "$tmp/fake" @SEED@
check "@SEED@ is replaced inside an argument" 0 '1 of 1' -- exp 4 1 -- "$tmp/fake" @SEED@
[[ "$(cat "$tmp/ran")" == "4" ]] || { echo "FAIL @SEED@ replacement"; errors=$((errors + 1)); }
check "a bound above the seed count is bad usage" 2 'exceeds' -- exp 1-3 4 -- "$tmp/fake" @SEED@
check "a bad seed list is bad usage" 2 'bad seed list' -- exp 1-x 1 -- "$tmp/fake" @SEED@

if (( errors > 0 )); then
  echo "$errors check(s) failed"
  exit 1
fi
echo "all checks passed"
