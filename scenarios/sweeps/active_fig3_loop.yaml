# A check of the reduced Fig. 3 (active_fig3_fast.yaml, the first ~50 m) on the whole 284 m campus loop
# (campus_tracking, 720 s, 1,000 particles, exact geometry MLS map): level and 5 deg down passive, and the
# active policy (active_fig3_loop_active.yaml), 3 seeds each (docs/active.md). Tilt sign: positive tilts DOWN.
#   scripts/experiments/active_fig3.sh scenarios/sweeps/active_fig3_loop.yaml OUT
# The full figure, 9 tilts x 10 seeds on the whole loop: active_fig3.yaml.
name: active_fig3_loop
scenarios: [campus_tracking]
configurations:
  - {name: passive_0, set: {localizer.algorithm.tilt_deg: 0}}
  - {name: passive_down5, set: {localizer.algorithm.tilt_deg: 5}}
seeds: 1-3
timeout_s: 14400
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
comparisons:
  - {a: passive_0, b: passive_down5, metric: position_error_mean_m}
