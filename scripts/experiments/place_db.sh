#!/usr/bin/env bash
# Builds the office image datasets and the place databases the coarse-to-fine figures use:
#   $OUT/office_image_db/         simloc dataset scenarios/office_image_db.yaml (database images, RGB-D + poses)
#   $OUT/office_image_query/      simloc dataset scenarios/office_image_query.yaml (hard queries: bad light, occluders)
#   $OUT/office_image_query_normal/  the same query route in the normally lit office without occluders
#   $OUT/office_image_db_sift.simplace, office_image_db_orb.simplace   simloc place build (2,048 words)
# OUT defaults to $SIMLOC_PLACE_CACHE, else build/place_cache (where scenarios look up `c2f.database`).
# --cached: skip what is up to date. The datasets are keyed ($OUT/KEY_DATA) by the scenario, world and robot
# files and the sources that make the images (render/, and sim/ but for the CLI, evaluation, sweeps, benches,
# COAG and mapping); the databases ($OUT/KEY) by the dataset key, the place-recognition sources and the build
# options. So a rebuilt binary whose image and database code did not change rebuilds nothing.
# --image-scale S: the detector's input scale (simloc place build --image-scale).
# Usage: scripts/experiments/place_db.sh [--words N] [--only-sift] [--image-scale S] [--cached]
set -euo pipefail
cd "$(dirname "$0")/../.."
S=${SIMLOC:-build/release/simloc}
OUT=${SIMLOC_PLACE_CACHE:-build/place_cache}
WORDS=2048
KINDS="sift orb"
SCALE=0.5
CACHED=0
while [ $# -gt 0 ]; do
  case $1 in
    --words) WORDS=$2; shift 2 ;;
    --only-sift) KINDS=sift; shift ;;
    --image-scale) SCALE=$2; shift 2 ;;
    --cached) CACHED=1; shift ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$OUT"
sources() { find "$@" -type f \( -name '*.cc' -o -name '*.h' \) | LC_ALL=C sort; }
DATA_KEY=$(cat scenarios/office_image_db.yaml scenarios/office_image_query.yaml worlds/office*.yaml robots/pioneer2at.yaml \
           $(sources render sim/common sim/control sim/physics sim/recording sim/robot sim/scenario sim/scene sim/sensors sim/world) \
           | md5sum | cut -d' ' -f1)
KEY=$DATA_KEY-$(cat $(sources localizer/place_recognition) | md5sum | cut -d' ' -f1)-$WORDS-${KINDS// /_}-$SCALE
if [ "$CACHED" = 1 ] && [ -f "$OUT/KEY" ] && [ "$(cat "$OUT/KEY")" = "$KEY" ]; then
  echo "place databases up to date in $OUT ($KEY)"
  exit 0
fi
rm -f "$OUT/KEY"
if [ "$CACHED" = 1 ] && [ -f "$OUT/KEY_DATA" ] && [ "$(cat "$OUT/KEY_DATA")" = "$DATA_KEY" ]; then
  echo "place datasets up to date in $OUT ($DATA_KEY); rebuilding the databases"
else
rm -f "$OUT/KEY_DATA"
nice -n 10 "$S" dataset scenarios/office_image_db.yaml --out "$OUT/office_image_db" --force
nice -n 10 "$S" dataset scenarios/office_image_query.yaml --out "$OUT/office_image_query" --force
# The control: the same query route and camera in the normally lit office without the occluders.
sed 's/^world: office_cluttered/world: office/; s/^name: office_image_query/name: office_image_query_normal/' \
  scenarios/office_image_query.yaml > "$OUT/office_image_query_normal.yaml"
nice -n 10 "$S" dataset "$OUT/office_image_query_normal.yaml" --out "$OUT/office_image_query_normal" --force
echo "$DATA_KEY" > "$OUT/KEY_DATA"
fi
for f in $KINDS; do
  nice -n 10 "$S" place build "$OUT/office_image_db" --features "$f" --words "$WORDS" --image-scale "$SCALE" \
    --out "$OUT/office_image_db_$f.simplace"
done
echo "$KEY" > "$OUT/KEY"
