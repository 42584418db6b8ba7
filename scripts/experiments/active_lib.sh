# Shared helpers of the active-MCL experiment scripts (sourced, not run). Bash; the statistics are in
# active_summary.py (python3 + SciPy, installed by scripts/setup).
# Tilts follow the project's convention everywhere: positive tilts the beam plane down.

SIMLOC="${SIMLOC:-build/release/simloc}"
PYTHON="${PYTHON:-/usr/bin/python3}"  # the Debian python that python3-scipy installs into
NICE="${NICE:-nice -n 10}"

# Expands "1-3,7" into "1 2 3 7".
expand_seeds() {
  local out=() part
  IFS=',' read -r -a parts <<<"$1"
  for part in "${parts[@]}"; do
    if [[ "$part" =~ ^([0-9]+)-([0-9]+)$ ]]; then
      out+=($(seq "${BASH_REMATCH[1]}" "${BASH_REMATCH[2]}"))
    else
      out+=("$part")
    fi
  done
  echo "${out[@]}"
}

# make_variant SRC DST NAME ALGORITHM_LINE [MAP_FILE] [PARTICLES]: a copy of scenario SRC with another name,
# algorithm line, optionally a map file (an MLS map built from scans) and another particle count.
make_variant() {
  local src="$1" dst="$2" name="$3" algo="$4" map_file="${5:-}" particles="${6:-}"
  sed -e "s|^name: .*|name: $name|" -e "s|^  algorithm: .*|  algorithm: $algo|" "$src" >"$dst"
  if [[ -n "$map_file" ]]; then
    sed -i -e "s|^  map: .*|  map: {file: $(realpath "$map_file")}|" "$dst"
  fi
  if [[ -n "$particles" ]]; then
    sed -i -e "s|^  particles: .*|  particles: $particles|" "$dst"
  fi
  # Scenario-relative paths (none in the campus files) would break in the copy; the world is named by name.
}

# run_seeds SCENARIO OUTDIR SEEDS...: one run per seed into OUTDIR/seed_N (kept when already complete), the exit
# code of each in OUTDIR/seed_N/exit_code (0 ok, 1 an expectation failed; both are results, none is dropped).
run_seeds() {
  local scenario="$1" outdir="$2"
  shift 2
  local seed
  for seed in "$@"; do
    local d="$outdir/seed_$seed"
    if [[ -f "$d/exit_code" && -f "$d/metrics.json" ]]; then continue; fi
    mkdir -p "$d"
    $NICE "$SIMLOC" run "$scenario" --out "$d" --seed "$seed" --quiet >"$d/stdout.txt" 2>"$d/stderr.txt"
    local rc=$?
    echo "$rc" >"$d/exit_code"
    if [[ $rc -gt 1 ]]; then
      echo "run failed (exit $rc): $scenario seed $seed, see $d/stderr.txt" >&2
      return 2
    fi
    echo "  $(basename "$outdir") seed $seed: exit $rc" >&2
  done
}
