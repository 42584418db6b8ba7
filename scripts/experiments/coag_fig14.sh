#!/usr/bin/env bash
# COAG Fig. 14 (docs/coag.md): global localization success rate (R = 1.0 within 15 resampling steps) against
# the sample count, COAG against unclassified, every seed reported with its Wilson 95 % interval; and the
# convergence rate R per update at the largest count (Fig. 14a).
# Seed 1 is the tuning seed, so the measured seeds are 2-21 (the default).
# Full size (the issue): COUNTS="1000 10000 30000 100000" SEEDS="2-21" SCENARIO=campus_coag_global.
# METHODS="coag" or "unclassified" runs one method only (the summary then lists what exists); RUN=0 only
# summarizes an existing OUT. Lanes that share OUT may run side by side (the variant files are written atomically).
# SET="key=value ..." passes each as `--set key=value` to every run (a variant of the scenarios; use its own OUT).
# Each run is started at nice -n 10 here, so start the script itself at nice 0 (nesting nice gives 19).
# Usage: COUNTS=... SEEDS=... MAP=aerial|mls METHODS=... SCENARIO=campus_coag_global scripts/experiments/coag_fig14.sh [OUT]
source "$(dirname "$0")/coag_common.sh"
OUT="${1:-runs/coag_fig14}"
COUNTS="${COUNTS:-1000 10000 30000 100000}"
SEEDS="${SEEDS:-2-21}"
METHODS="${METHODS:-coag unclassified}"
RUN="${RUN:-1}"
SET_ARGS=()
for kv in ${SET:-}; do SET_ARGS+=(--set "$kv"); done
MAP="${MAP:-aerial}"
SCENARIO="${SCENARIO:-campus_coag_global}"
IFS=- read -r S0 S1 <<<"$SEEDS"
mkdir -p "$OUT"
for method in $METHODS; do
  [[ "$RUN" == 1 ]] || break
  scenario="${SCENARIO/coag/$method}"
  for n in $COUNTS; do
    yaml="$OUT/${scenario}_${n}_$MAP.yaml"
    variant "$scenario" "$yaml.$$" "$n" "$MAP" && mv -f "$yaml.$$" "$yaml"
    for (( s = S0; s <= ${S1:-$S0}; ++s )); do
      run="$OUT/$method/$MAP/n$n/seed$s"
      nice -n 10 "$SIMLOC" run "$yaml" --seed "$s" --out "$run" --quiet --force ${SET_ARGS[@]+"${SET_ARGS[@]}"} > /dev/null 2>&1 || true
    done
  done
done
python3 - "$OUT" "$MAP" "$COUNTS" "$S0" "${S1:-$S0}" <<'PY'
import json, math, sys
out, mp, counts, s0, s1 = sys.argv[1], sys.argv[2], sys.argv[3].split(), int(sys.argv[4]), int(sys.argv[5])
def wilson(k, n, z=1.96):
    if n == 0: return (0, 0)
    p = k / n; d = 1 + z * z / n; c = p + z * z / (2 * n); h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (max(0.0, (c - h) / d), min(1.0, (c + h) / d))
print("method        samples  success  rate   Wilson 95%     failed seeds")
for method in ("coag", "unclassified"):
    for n in counts:
        ok, failed, missing = 0, [], []
        for s in range(s0, s1 + 1):
            try:
                m = json.load(open(f"{out}/{method}/{mp}/n{n}/seed{s}/metrics.json"))
            except OSError:
                missing.append(s); continue
            if m["global_success"] and m["success_update"] is not None and 0 <= m["success_update"] < 15: ok += 1
            else: failed.append(s)
        k = s1 - s0 + 1 - len(missing)
        if k == 0: continue
        lo, hi = wilson(ok, k)
        print(f"{method:13s} {n:>7s}  {ok:3d}/{k:<3d} {ok / max(k, 1):5.2f}  [{lo:.2f}, {hi:.2f}]  {failed}{' missing ' + str(missing) if missing else ''}")
n = counts[-1]
print(f"\nR (share of particles within 1 m) per update at {n} samples, mean over seeds:")
for method in ("coag", "unclassified"):
    rows = []
    for s in range(s0, s1 + 1):
        try: rows.append([u.get("convergence_rate", float("nan")) for u in json.load(open(f"{out}/{method}/{mp}/n{n}/seed{s}/metrics.json"))["per_update"]])
        except OSError: pass
    steps = min((len(r) for r in rows), default=0)
    print(f"{method:13s} " + " ".join(f"{sum(r[i] for r in rows) / len(rows):.2f}" for i in range(min(steps, 20))))
PY
