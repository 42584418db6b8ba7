# COAG paper, Fig. 14: global localization success (every particle within 1 m, within 15 resampling steps)
# against the sample count, COAG against unclassified fixed-tilt scans, on the aerial elevation map with survey
# errors (docs/coag.md). Wilson intervals per point are in summary.json. Full size: 2 x 4 x 20 = 160 runs; the
# 100,000-sample runs take the longest.
#   simloc sweep scenarios/sweeps/coag_fig14.yaml --out runs/sweeps/coag_fig14 --jobs 2
# This is the full 120 x 80 m region; the measured figure (session 10) is the 30 x 20 m region of the _fast
# scenarios: SCENARIO=campus_coag_global_fast scripts/experiments/coag_fig14.sh.
name: coag_fig14
scenarios: [campus_coag_global, campus_unclassified_global]
grid:
  localizer.particles: [1000, 10000, 30000, 100000]
seeds: 2-21  # seed 1 is the tuning seed (docs/coag.md)
timeout_s: 14400
metrics:
  global_success: global_success
  success_update: success_update
  position_error_mean_m: position_error_m.mean
curves:
  convergence_rate: per_update[].convergence_rate
