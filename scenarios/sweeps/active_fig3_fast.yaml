# Reduced Fig. 3 of the active-MCL paper (what docs/active.md reports): campus_tracking_fast (the first ~50 m
# of the loop, 90 s, 40 beams per update) with 1,000 particles as in the paper, 9 fixed tilts and the active
# policy (default gain settings), 10 seeds each. Tilt sign: positive tilts the beam DOWN. Exact geometry MLS map.
#   simloc sweep scenarios/sweeps/active_fig3_fast.yaml --out runs/sweeps/active_fig3_fast --jobs 2
# Full size: active_fig3.yaml.
name: active_fig3_fast
scenarios: [campus_tracking_fast]
configurations:
  - {name: passive_up15, set: {localizer.algorithm.tilt_deg: -15, localizer.particles: 1000}}
  - {name: passive_up10, set: {localizer.algorithm.tilt_deg: -10, localizer.particles: 1000}}
  - {name: passive_up5, set: {localizer.algorithm.tilt_deg: -5, localizer.particles: 1000}}
  - {name: passive_0, set: {localizer.algorithm.tilt_deg: 0, localizer.particles: 1000}}
  - {name: passive_down3, set: {localizer.algorithm.tilt_deg: 3, localizer.particles: 1000}}
  - {name: passive_down5, set: {localizer.algorithm.tilt_deg: 5, localizer.particles: 1000}}
  - {name: passive_down8, set: {localizer.algorithm.tilt_deg: 8, localizer.particles: 1000}}
  - {name: passive_down10, set: {localizer.algorithm.tilt_deg: 10, localizer.particles: 1000}}
  - {name: passive_down15, set: {localizer.algorithm.tilt_deg: 15, localizer.particles: 1000}}
seeds: 1-10
timeout_s: 3600
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
comparisons:
  - {a: passive_0, b: passive_down5, metric: position_error_mean_m}
  - {a: passive_0, b: passive_down10, metric: position_error_mean_m}
