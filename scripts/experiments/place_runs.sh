# Sourced by place_global.sh and place_kidnap.sh: one `simloc run` per (method, seed), JOBS at a time, of
# scenarios/office_METHOD_SUFFIX.yaml into OUT/METHOD/seed_S, with the exact command in DIR/command and the
# exit code in DIR/exit_code. Needs S (the simloc binary), OUT, NICE, JOBS, METHODS (comma-separated), from, to.
#   run_place_seeds SUFFIX        (e.g. global_fast, kidnap)
run_place_one() {
  local m=$1 s=$2 d="$OUT/$1/seed_$2"
  mkdir -p "$d"
  local cmd=(nice -n "$NICE" "$S" run "scenarios/office_${m}_${SUFFIX}.yaml" --seed "$s" --out "$d" --quiet --force)
  echo "${cmd[*]}" > "$d/command"
  "${cmd[@]}"
  echo $? > "$d/exit_code"
  echo "$m seed $s: exit $(cat "$d/exit_code")"
}
run_place_seeds() {
  SUFFIX=$1
  export -f run_place_one
  export S OUT NICE SUFFIX
  local m s
  for m in ${METHODS//,/ }; do
    for s in $(seq "$from" "$to"); do echo "$m $s"; done
  done | xargs -P "$JOBS" -L 1 bash -c 'run_place_one $0 $1'
}
