# Reduced Fig. 16 (docs/coag.md): the fast tracking variants (the first 54 m of the route, 500 particles),
# COAG against unclassified on the aerial map, seeds 1-5 (seed 1 is the one the tempering was chosen on).
#   simloc sweep scenarios/sweeps/coag_fig16_fast.yaml --out runs/sweeps/coag_fig16_fast --jobs 2
# Full size: scenarios/sweeps/coag_fig16.yaml.
name: coag_fig16_fast
scenarios: [campus_coag_tracking_fast, campus_unclassified_tracking_fast]
seeds: 1-5
timeout_s: 1800
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
  lost_share: status.share.lost
  first_lost_update: status.first_lost_update
comparisons:
  - {a: campus_coag_tracking_fast, b: campus_unclassified_tracking_fast, metric: position_error_mean_m}
