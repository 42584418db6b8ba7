#!/usr/bin/env bash
# Retrieval table of docs/place_recognition.md: top-1 / top-3 correct for SIFT and ORB x re-ranking on/off x
# both scores (Eq. 5, Eq. 6), against pose ground truth (1 m / 30 deg, 1.5 m / 45 deg) and co-visibility, on the
# hard query set (office_image_query: bad light, occluders, new route) and on the same route in normal light.
# Needs the datasets and databases of place_db.sh (run it first). Writes $OUT/retrieval_<features>_<queries>.json
# and prints the tables. Usage: scripts/experiments/place_retrieval.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
S=${SIMLOC:-build/release/simloc}
OUT=${SIMLOC_PLACE_CACHE:-build/place_cache}
for f in sift orb; do
  [ -f "$OUT/office_image_db_$f.simplace" ] || continue
  for q in office_image_query office_image_query_normal; do
    nice -n 10 "$S" place eval "$OUT/office_image_db_$f.simplace" --db-dataset "$OUT/office_image_db" \
      --queries "$OUT/$q" --json > "$OUT/retrieval_${f}_$q.json"
    nice -n 10 "$S" place eval "$OUT/office_image_db_$f.simplace" --db-dataset "$OUT/office_image_db" --queries "$OUT/$q" \
      2>/dev/null | sed 's/^/  /' || true
  done
done
python3 - "$OUT" <<'PY'
import json, os, sys
out = sys.argv[1]
print("| features | queries | score | re-rank | top-1 / top-3, 1 m 30 deg | 1.5 m 45 deg | co-visible | PnP error of correct top-1 (median) | ms/query |")
print("|---|---|---|---|---|---|---|---|---|")
for f in ("sift", "orb"):
    for q in ("office_image_query", "office_image_query_normal"):
        p = os.path.join(out, f"retrieval_{f}_{q}.json")
        if not os.path.exists(p):
            continue
        j = json.load(open(p))
        n = j["query_images"]
        a = j["queries_with_a_correct_image"]
        for c in j["configs"]:
            cell = lambda k: f"{c[k]['top1']}/{c[k]['top3']} of {n} ({100*c[k]['top1']/n:.0f} / {100*c[k]['top3']/n:.0f} %)"
            print(f"| {f} | {q} (any correct: {a['pose_1m_30deg']} / {a['pose_1.5m_45deg']} / {a['covisible']}) | {c['score']} | "
                  f"{'on' if c['rerank'] else 'off'} | {cell('pose_1m_30deg')} | {cell('pose_1.5m_45deg')} | {cell('covisible')} | "
                  f"{c['top1_pnp_position_error_median_m']:.2f} m, {c['top1_pnp_heading_error_median_deg']:.1f} deg (n {c['top1_pnp_correct']}) | {c['query_ms_mean']:.0f} |")
PY
