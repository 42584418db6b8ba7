#!/usr/bin/env bash
# COAG Fig. 16 (docs/coag.md): tracking along the >= 600 m route (campus main loop driven 2.15 times), COAG
# against unclassified, every seed: mean and max position error, mean yaw error, whether and where the run got
# lost (status lost, or error > 5 m: the first time and the distance driven by then).
# Full size (the issue): SEEDS="1-10" SCENARIO=campus_coag_tracking. Reduced: SCENARIO=campus_coag_tracking_fast.
# Usage: SEEDS=... MAP=aerial|mls SCENARIO=... scripts/experiments/coag_fig16.sh [OUT]
source "$(dirname "$0")/coag_common.sh"
OUT="${1:-runs/coag_fig16}"
SEEDS="${SEEDS:-1-10}"
MAP="${MAP:-aerial}"
SCENARIO="${SCENARIO:-campus_coag_tracking}"
IFS=- read -r S0 S1 <<<"$SEEDS"
mkdir -p "$OUT"
for method in coag unclassified; do
  scenario="${SCENARIO/coag/$method}"
  yaml="$OUT/${scenario}_$MAP.yaml"
  variant "$scenario" "$yaml" "" "$MAP"
  for (( s = S0; s <= ${S1:-$S0}; ++s )); do
    nice -n 10 "$SIMLOC" run "$yaml" --seed "$s" --out "$OUT/$method/$MAP/seed$s" --quiet --force > /dev/null 2>&1 || true
  done
done
python3 - "$OUT" "$MAP" "$S0" "${S1:-$S0}" <<'PY'
import json, math, sys
out, mp, s0, s1 = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
def tum(p):
    return [list(map(float, l.split())) for l in open(p) if l.strip() and not l.startswith("#")]
print("method        seed  mean m   max m  yaw deg  lost (first t s / distance m)")
for method in ("coag", "unclassified"):
    means = []
    for s in range(s0, s1 + 1):
        d = f"{out}/{method}/{mp}/seed{s}"
        try: m = json.load(open(f"{d}/metrics.json"))
        except OSError: print(f"{method:13s} {s:4d}  missing"); continue
        gt, est = tum(f"{d}/groundtruth.tum"), tum(f"{d}/estimate.tum")
        lost, dist, last = None, 0.0, None
        gi = 0
        for e in est:
            while gi + 1 < len(gt) and gt[gi + 1][0] <= e[0]:
                if last is not None: dist += math.dist(gt[gi + 1][1:3], gt[gi][1:3])
                gi += 1; last = gi
            if math.dist(e[1:3], gt[gi][1:3]) > 5.0: lost = (e[0], dist); break
        statuses = [u.get("status") for u in m["per_update"]]
        if lost is None and "lost" in statuses:
            i = statuses.index("lost"); t = m["per_update"][i]["stamp_s"]; lost = (t, float("nan"))
        pe, ye = m["position_error_m"], m["yaw_error_deg"]
        means.append(pe["mean"])
        print(f"{method:13s} {s:4d}  {pe['mean']:6.2f}  {pe['max']:6.2f}  {ye['mean']:6.2f}   " + ("no" if lost is None else f"yes ({lost[0]:.0f} s / {lost[1]:.0f} m)"))
    if means:
        mu = sum(means) / len(means); sd = math.sqrt(sum((x - mu) ** 2 for x in means) / max(len(means) - 1, 1))
        print(f"{method:13s} all   mean of means {mu:.2f} m, sd {sd:.2f} m over {len(means)} runs")
PY
