#!/usr/bin/env bash
# COAG Table I (docs/coag.md): feature range errors at random campus poses against the aerial elevation map,
# and the controls (exact aerial survey, exact MLS map), plus the Fig. 9 picture of one sweep.
# Usage: scripts/experiments/coag_table.sh [OUT_DIR] ; POSES (default 1000) and SEED (1) from the environment.
source "$(dirname "$0")/coag_common.sh"
OUT="${1:-runs/coag_table}"
POSES="${POSES:-1000}"
SEED="${SEED:-1}"
mkdir -p "$OUT"
for map in aerial exact-aerial mls; do
  nice -n 10 "$SIMLOC" coag table --world campus --poses "$POSES" --seed "$SEED" --map "$map" --json > "$OUT/table_$map.json"
  echo "$map: $(python3 -c "import json,sys; t=json.load(open(sys.argv[1]))['table']; print(' '.join('%s %.2f m' % (k, v['mean_abs_error_m']) for k, v in t.items()))" "$OUT/table_$map.json")"
done
nice -n 10 "$SIMLOC" coag table --world campus --poses 1 --seed "${PICTURE_SEED:-3}" --picture "$OUT/coag_sweep.png" > /dev/null
echo "picture: $OUT/coag_sweep.png"
