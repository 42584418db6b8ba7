#!/usr/bin/env bash
# Success-rate check of one experiment over all of its seeds, so no seed is left out of a test: runs COMMAND once
# per seed (every @SEED@ in it replaced by the seed), counts the seeds whose run exits 0 (all the scenario's
# expectations held), prints each seed's outcome and the rate with its Wilson score 95 % interval, and passes
# when at least MIN_SUCCESSES seeds succeeded. Bash and awk only, so a fresh machine without python runs it.
#
# Usage: success_rate.sh NAME SEEDS MIN_SUCCESSES -- COMMAND [ARGS...]
#   SEEDS: comma-separated seeds and ranges, e.g. "1-10" or "1-3,7,11-15".
# Exit: 0 when successes >= MIN_SUCCESSES; 1 when below; 2 on bad usage or when a run neither succeeded (0) nor
# failed an expectation (1), e.g. bad input or a crash: that is a broken experiment, not a failed seed.
set -uo pipefail

usage() {
  echo "usage: $0 NAME SEEDS MIN_SUCCESSES -- COMMAND [ARGS...]" >&2
  exit 2
}

[[ $# -ge 5 && "$4" == "--" ]] || usage
name="$1"
seed_spec="$2"
min_successes="$3"
shift 4
[[ "$min_successes" =~ ^[0-9]+$ ]] || { echo "$0: MIN_SUCCESSES must be a non-negative integer" >&2; exit 2; }

seeds=()
IFS=',' read -r -a parts <<<"$seed_spec"
for part in "${parts[@]}"; do
  if [[ "$part" =~ ^([0-9]+)-([0-9]+)$ ]]; then
    from="${BASH_REMATCH[1]}" to="${BASH_REMATCH[2]}"
    (( from <= to )) || { echo "$0: empty seed range '$part'" >&2; exit 2; }
    for (( s = from; s <= to; ++s )); do seeds+=("$s"); done
  elif [[ "$part" =~ ^[0-9]+$ ]]; then
    seeds+=("$part")
  else
    echo "$0: bad seed list '$seed_spec'" >&2
    exit 2
  fi
done
n=${#seeds[@]}
(( min_successes <= n )) || { echo "$0: MIN_SUCCESSES $min_successes exceeds the $n seeds" >&2; exit 2; }

successes=0
failed=()
broken=()
for seed in "${seeds[@]}"; do
  cmd=()
  for arg in "$@"; do cmd+=("${arg//@SEED@/$seed}"); done
  start=$SECONDS
  "${cmd[@]}" >/dev/null 2>&1
  code=$?
  case $code in
    0) successes=$((successes + 1)); outcome="success" ;;
    1) failed+=("$seed"); outcome="FAILED (an expectation did not hold)" ;;
    *) broken+=("$seed"); outcome="ERROR (exit $code)" ;;
  esac
  echo "$name seed $seed: $outcome, $((SECONDS - start)) s"
done

LC_ALL=C awk -v name="$name" -v k="$successes" -v n="$n" -v min="$min_successes" 'BEGIN {
  z = 1.959964  # two-sided 95 %
  p = k / n
  d = 1 + z * z / n
  c = (p + z * z / (2 * n)) / d
  h = z * sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
  lo = c - h; hi = c + h
  if (lo < 0) lo = 0
  if (hi > 1) hi = 1
  printf "%s: %d of %d seeds succeeded (%.1f %%), Wilson 95 %% interval [%.1f %%, %.1f %%]; bound: at least %d\n",
         name, k, n, 100 * p, 100 * lo, 100 * hi, min
}'
(( ${#failed[@]} == 0 )) || echo "$name: failed seeds: ${failed[*]}"
if (( ${#broken[@]} > 0 )); then
  echo "$name: ERROR: seeds ${broken[*]} did not run to an outcome (bad input or a crash)"
  exit 2
fi
if (( successes < min_successes )); then
  echo "$name: FAIL: $successes < $min_successes"
  exit 1
fi
echo "$name: PASS"
