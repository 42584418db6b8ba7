#!/usr/bin/env bash
# Retrieval table of docs/place_recognition.md: top-1 / top-3 correct for each place database x re-ranking
# on/off x both scores (Eq. 5, Eq. 6), against pose ground truth (1 m / 30 deg, 1.5 m / 45 deg) and
# co-visibility, on the hard query set (office_image_query: bad light, occluders, new route) and on the same
# route in normal light (office_image_query_normal).
# Needs the datasets of place_db.sh in $SIMLOC_PLACE_CACHE (default build/place_cache). Databases: the
# arguments, default the SIFT and ORB databases of place_db.sh. Writes $OUT/retrieval_<db>_<queries>.json
# (OUT default build/experiments/place_retrieval; the cache is only read) and prints the table.
# Usage: scripts/experiments/place_retrieval.sh [DB.simplace ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
S=${SIMLOC:-build/release/simloc}
CACHE=${SIMLOC_PLACE_CACHE:-build/place_cache}
OUT=${OUT:-build/experiments/place_retrieval}
mkdir -p "$OUT"
dbs=("$@")
[ ${#dbs[@]} -gt 0 ] || dbs=("$CACHE/office_image_db_sift.simplace" "$CACHE/office_image_db_orb.simplace")
for db in "${dbs[@]}"; do
  [ -f "$db" ] || { echo "skipping $db (missing; build it with place_db.sh or simloc place build)" >&2; continue; }
  name=$(basename "$db" .simplace)
  for q in office_image_query office_image_query_normal; do
    echo "+ $S place eval $db --db-dataset $CACHE/office_image_db --queries $CACHE/$q --json" >&2
    nice -n 10 "$S" place eval "$db" --db-dataset "$CACHE/office_image_db" --queries "$CACHE/$q" --json \
      > "$OUT/retrieval_${name}_$q.json"
  done
done
python3 - "$OUT" <<'PY'
import glob, json, os, sys
out = sys.argv[1]
print("| database | queries (any correct: 1 m 30 deg / 1.5 m 45 deg / co-visible) | score | re-rank | top-1 / top-3, 1 m 30 deg | 1.5 m 45 deg | co-visible | PnP error of correct top-1 (median) | ms/query |")
print("|---|---|---|---|---|---|---|---|---|")
for p in sorted(glob.glob(os.path.join(out, "retrieval_*.json"))):
    j = json.load(open(p))
    n = j["query_images"]
    a = j["queries_with_a_correct_image"]
    name = os.path.basename(j["database"]).replace(".simplace", "")
    q = os.path.basename(j["queries"].rstrip("/"))
    for c in j["configs"]:
        cell = lambda k: f"{c[k]['top1']} / {c[k]['top3']} ({100*c[k]['top1']/n:.0f} / {100*c[k]['top3']/n:.0f} %)"
        print(f"| {name} | {q} ({a['pose_1m_30deg']} / {a['pose_1.5m_45deg']} / {a['covisible']} of {n}) | {c['score']} | "
              f"{'on' if c['rerank'] else 'off'} | {cell('pose_1m_30deg')} | {cell('pose_1.5m_45deg')} | {cell('covisible')} | "
              f"{c['top1_pnp_position_error_median_m']:.2f} m, {c['top1_pnp_heading_error_median_deg']:.1f} deg (n {c['top1_pnp_correct']}) | {c['query_ms_mean']:.0f} |")
PY
