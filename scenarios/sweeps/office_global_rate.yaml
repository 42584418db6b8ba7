# Long: every seed of docs/localizer.md's office_global row (10 of 10 -> 72 % -> 8).
# Success-rate check: passes (exit 0) when at least 8 of the seeds 1-10 succeed (every expectation held).
name: office_global_rate
scenarios: [office_global]
seeds: 1-10
timeout_s: 7200
metrics:
  position_error_mean_m: position_error_m.mean
  yaw_error_mean_deg: yaw_error_deg.mean
  converged_after_update: converged_after_update
expect:
  - {min_successes: 8}
