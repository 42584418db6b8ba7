# Shared helpers of the COAG experiment scripts (sourced): the binary, a scenario variant written with sed
# (particle count, map), and the summaries (python3 over each run's metrics.json).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
SIMLOC="${SIMLOC:-$ROOT/build/release/simloc}"
[[ -x "$SIMLOC" ]] || { echo "build first: $SIMLOC is missing" >&2; exit 2; }

# variant SCENARIO OUT_YAML [PARTICLES] [MAP]: a copy of scenarios/SCENARIO.yaml with the particle count and,
# for MAP=mls, the exact MLS map (from the world geometry, 0.1 m) instead of the aerial elevation map.
variant() {
  local scenario="$1" out="$2" particles="${3:-}" map="${4:-aerial}"
  cp "$ROOT/scenarios/$scenario.yaml" "$out"
  [[ -n "$particles" ]] && sed -i "s|^  particles: .*|  particles: $particles|" "$out"
  if [[ "$map" == "mls" ]]; then
    sed -i "s|map: {build: {kind: elevation, source: aerial, cell_m: 0.25}}|map: {build: {kind: mls, source: geometry, cell_m: 0.1}}|" "$out"
  fi
  return 0  # world and robot are named by name, so the copy resolves them from anywhere
}
