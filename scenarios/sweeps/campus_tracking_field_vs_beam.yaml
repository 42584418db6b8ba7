# Long: campus_tracking (beam model) against campus_tracking_field (likelihood-field model for the whole run) on
# seeds 2-11 (seed 1 tuned the field model's parameters). Welch and Mann-Whitney on the mean position error;
# each run's mean update time is in its timing.json (not in metrics.json, which stays byte-identical).
# docs/benchmarks.md, "Issue 15, helper C (session 10)".
name: campus_tracking_field_vs_beam
scenarios: [campus_tracking, campus_tracking_field]
seeds: 2-11
timeout_s: 7200
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
  status_share_lost: status.share.lost
comparisons:
  - {a: c000, b: c001, metric: position_error_mean_m}
  - {a: c000, b: c001, metric: yaw_error_mean_deg}
