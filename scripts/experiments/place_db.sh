#!/usr/bin/env bash
# Builds the office image datasets and the place databases the coarse-to-fine figures use:
#   $OUT/office_image_db/         simloc dataset scenarios/office_image_db.yaml (database images, RGB-D + poses)
#   $OUT/office_image_query/      simloc dataset scenarios/office_image_query.yaml (hard queries: bad light, occluders)
#   $OUT/office_image_query_normal/  the same query route in the normally lit office without occluders
#   $OUT/office_image_db_sift.simplace, office_image_db_orb.simplace   simloc place build (2,048 words)
# OUT defaults to $SIMLOC_PLACE_CACHE, else build/place_cache (where scenarios look up `c2f.database`).
# --cached: skip everything when $OUT/KEY holds the hash of the inputs (the scenario, world and robot files, the
# simloc binary) of the last complete build, so the ctest fixture rebuilds only when one of them changed.
# Usage: scripts/experiments/place_db.sh [--words N] [--only-sift] [--cached]
set -euo pipefail
cd "$(dirname "$0")/../.."
S=${SIMLOC:-build/release/simloc}
OUT=${SIMLOC_PLACE_CACHE:-build/place_cache}
WORDS=2048
KINDS="sift orb"
CACHED=0
while [ $# -gt 0 ]; do
  case $1 in
    --words) WORDS=$2; shift 2 ;;
    --only-sift) KINDS=sift; shift ;;
    --cached) CACHED=1; shift ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$OUT"
KEY=$(cat scenarios/office_image_db.yaml scenarios/office_image_query.yaml worlds/office*.yaml robots/pioneer2at.yaml "$S" \
      | md5sum | cut -d' ' -f1)-$WORDS-${KINDS// /_}
if [ "$CACHED" = 1 ] && [ -f "$OUT/KEY" ] && [ "$(cat "$OUT/KEY")" = "$KEY" ]; then
  echo "place databases up to date in $OUT ($KEY)"
  exit 0
fi
rm -f "$OUT/KEY"
nice -n 10 "$S" dataset scenarios/office_image_db.yaml --out "$OUT/office_image_db" --force
nice -n 10 "$S" dataset scenarios/office_image_query.yaml --out "$OUT/office_image_query" --force
# The control: the same query route and camera in the normally lit office without the occluders.
sed 's/^world: office_cluttered/world: office/; s/^name: office_image_query/name: office_image_query_normal/' \
  scenarios/office_image_query.yaml > "$OUT/office_image_query_normal.yaml"
nice -n 10 "$S" dataset "$OUT/office_image_query_normal.yaml" --out "$OUT/office_image_query_normal" --force
for f in $KINDS; do
  nice -n 10 "$S" place build "$OUT/office_image_db" --features "$f" --words "$WORDS" \
    --out "$OUT/office_image_db_$f.simplace"
done
echo "$KEY" > "$OUT/KEY"
