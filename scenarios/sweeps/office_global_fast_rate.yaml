# Fast (default suite): the success-rate check of two seeds of office_global_fast.
# Success-rate check: passes (exit 0) when at least 2 of the seeds 1-2 succeed (every expectation held).
name: office_global_fast_rate
scenarios: [office_global_fast]
seeds: 1-2
timeout_s: 7200
metrics:
  position_error_mean_m: position_error_m.mean
  yaw_error_mean_deg: yaw_error_deg.mean
  converged_after_update: converged_after_update
expect:
  - {min_successes: 2}
