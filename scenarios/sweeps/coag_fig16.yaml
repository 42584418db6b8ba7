# COAG paper, Fig. 16: tracking along the 612 m route (the main loop driven 2.15 times), COAG against the
# unclassified fixed-tilt baseline on the aerial elevation map with survey errors (docs/coag.md). Full size:
# 2 x 10 = 20 runs of 1,020 s simulated each.
#   simloc sweep scenarios/sweeps/coag_fig16.yaml --out runs/sweeps/coag_fig16 --jobs 2
# Reduced (what docs/coag.md reports under load): scenarios/sweeps/coag_fig16_fast.yaml.
name: coag_fig16
scenarios: [campus_coag_tracking, campus_unclassified_tracking]
seeds: 1-10
timeout_s: 14400
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
  lost_share: status.share.lost
  first_lost_update: status.first_lost_update
comparisons:
  - {a: campus_coag_tracking, b: campus_unclassified_tracking, metric: position_error_mean_m}
