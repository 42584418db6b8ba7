# COAG paper, Fig. 16 on the exact MLS map (issue 11, item 4; docs/coag.md): the same 612 m route, COAG and the
# unclassified fixed-tilt baseline, with the aerial elevation map replaced by the exact MLS map and nothing
# else changed, to show that the losses on the aerial map come from its viewpoint. 2 x 10 runs:
#   simloc sweep scenarios/sweeps/coag_fig16_mls.yaml --out runs/sweeps/coag_fig16_mls --jobs 2
name: coag_fig16_mls
scenarios: [campus_coag_tracking_mls, campus_unclassified_tracking_mls]
seeds: 2-11
timeout_s: 14400
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
  lost_share: status.share.lost
  first_lost_update: status.first_lost_update
comparisons:
  - {a: campus_coag_tracking_mls, b: campus_unclassified_tracking_mls, metric: position_error_mean_m}
