# Sourced by active_fig3.sh, active_fig4.sh and active_kidnap.sh: runs a passive sweep file and its _active
# twin (a --set cannot swap the algorithm mapping, so each figure is two sweeps) into OUT/passive and
# OUT/active. Resumable: rerun the same command. Exits on bad input (2) or when stopped (130).
#   run_active_sweeps SWEEP_FILE OUT
run_active_sweeps() {
  local sweep=$1 out=$2 part file rc
  for part in passive active; do
    file="$sweep"
    [[ $part == active ]] && file="${sweep%.yaml}_active.yaml"
    nice -n 10 "${SIMLOC:-build/release/simloc}" sweep "$file" --out "$out/$part" --jobs "${JOBS:-2}"
    rc=$?
    [[ $rc -eq 2 || $rc -eq 130 ]] && exit $rc
  done
}
