# Long: every seed of docs/localizer.md's office_tracking row (2 of 2 -> 34 % -> 1).
# Success-rate check: passes (exit 0) when at least 1 of the seeds 1-2 succeed (every expectation held).
name: office_tracking_rate
scenarios: [office_tracking]
seeds: 1-2
timeout_s: 7200
metrics:
  position_error_mean_m: position_error_m.mean
  yaw_error_mean_deg: yaw_error_deg.mean
  converged_after_update: converged_after_update
expect:
  - {min_successes: 1}
