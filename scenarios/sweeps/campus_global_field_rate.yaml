# Long: campus_global_field on the seeds of campus_global_rate, with the same bound, so the likelihood-field
# global start is held to campus_global's accuracy (docs/benchmarks.md, "Likelihood-field global start").
# Success-rate check: passes (exit 0) when at least 11 of the seeds 1-15 succeed (every expectation held).
name: campus_global_field_rate
scenarios: [campus_global_field]
seeds: 1-15
timeout_s: 7200
metrics:
  position_error_mean_m: position_error_m.mean
  yaw_error_mean_deg: yaw_error_deg.mean
  converged_after_update: converged_after_update
expect:
  - {min_successes: 11}
