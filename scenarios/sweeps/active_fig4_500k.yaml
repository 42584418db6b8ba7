# Active-MCL paper, Fig. 4 at the paper's size: global localization on the WHOLE campus (195 x 146 m,
# campus_global_500k: 500,000 particles, 30 s), R (share of particles within 1 m of the truth) per resampling step, active against passive (level laser), mean and band over seeds, and
# the histogram of the tilts the active policy chose (docs/active.md). Tilt sign: positive tilts the beam DOWN.
# Exact geometry MLS map. The steps until R >= 0.9 and the area under R, with Welch t-tests, are computed from
# the runs by scripts/experiments/active_fig4.sh (which runs this sweep first).
# The paper's 500,000 particles, 5 seeds (100,000 over 120 x 80 m on 20 seeds: active_fig4.yaml), seed by seed:
#   SHARDS=5 JOBS=1 scripts/experiments/active_fig4.sh scenarios/sweeps/active_fig4_500k.yaml OUT
name: active_fig4_500k
scenarios: [campus_global_500k]
configurations:
  - {name: passive, set: {localizer.algorithm.tilt_deg: 0}}
seeds: 1-5
timeout_s: 36000
metrics:
  global_success: global_success
  success_update: success_update
  converged_after_update: converged_after_update
  position_error_mean_converged_m: position_error_m.mean_converged
curves:
  convergence_rate: per_update[].convergence_rate
