# Sourced by active_fig3.sh, active_fig4.sh and active_kidnap.sh: runs a passive sweep file and its _active
# twin (a --set cannot swap the algorithm mapping, so each figure is two sweeps) into OUT/passive and
# OUT/active. Resumable: rerun the same command. Exits on bad input (2) or when stopped (130).
# SHARDS=N (N = the number of seeds) runs seed by seed instead: shard I/N of the passive sweep, then of the
# active one, into OUT/passive_shardI and OUT/active_shardI, so that a run stopped early has every configuration
# at the first seeds rather than all seeds of the first configurations (a sweep runs configuration by
# configuration; run k is in shard k mod N, so with N = the seed count shard I is seed I+1 of every
# configuration). active_summary.py reads every OUT/*/results.csv, shards or not.
#   run_active_sweeps SWEEP_FILE OUT
run_active_sweeps() {
  local sweep=$1 out=$2 part file rc i
  local shards=${SHARDS:-1}
  for ((i = 0; i < shards; ++i)); do
    for part in passive active; do
      file="$sweep"
      [[ $part == active ]] && file="${sweep%.yaml}_active.yaml"
      if [[ $shards -eq 1 ]]; then
        nice -n 10 "${SIMLOC:-build/release/simloc}" sweep "$file" --out "$out/$part" --jobs "${JOBS:-2}"
      else
        nice -n 10 "${SIMLOC:-build/release/simloc}" sweep "$file" --out "$out/${part}_shard$i" \
          --shard "$i/$shards" --jobs "${JOBS:-2}"
      fi
      rc=$?
      [[ $rc -eq 2 || $rc -eq 130 ]] && exit $rc
    done
  done
}
