# Active-MCL paper, Fig. 4, reduced: global localization in part of the campus, R (share of particles within
# 1 m of the truth) per resampling step, active against passive (level laser), mean and band over seeds, and
# the histogram of the tilts the active policy chose (docs/active.md). Tilt sign: positive tilts the beam DOWN.
# MLS map from campus_mapping's scans (the _scans scenarios); the exact-map twin is active_fig4_fast.yaml. The steps until R >= 0.9 and the area under R, with Welch t-tests, are computed from
# the runs by scripts/experiments/active_fig4.sh (which runs this sweep first).
# Reduced, as active_fig4_fast.yaml on the other map: campus_global_fast_scans, 20,000 particles over 30 x 20 m, 30 s, 20 seeds:
#   simloc sweep scenarios/sweeps/active_fig4_fast_scans.yaml --out runs/sweeps/active_fig4_fast_scans --jobs 2
name: active_fig4_fast_scans
scenarios: [campus_global_fast_scans]
configurations:
  - {name: passive, set: {localizer.algorithm.tilt_deg: 0}}
seeds: 1-20
timeout_s: 3600
metrics:
  global_success: global_success
  success_update: success_update
  converged_after_update: converged_after_update
  position_error_mean_converged_m: position_error_m.mean_converged
curves:
  convergence_rate: per_update[].convergence_rate
