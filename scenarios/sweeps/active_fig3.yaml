# Active-MCL paper, Fig. 3: tracking error on the campus 284 m loop against a fixed tilt (passive), with the
# active policy as the reference line (its own sweep, active_fig3_active.yaml: a --set cannot swap the algorithm mapping), and the histogram of the tilts the active policy chose (docs/active.md).
# Tilt sign: positive tilts the beam DOWN (project convention), so the paper's "3 deg down" is tilt_deg 3.
# Exact geometry MLS map (the control); the map from a mapping run's scans is active_fig3_scans.yaml.
# Full size: 9 tilts x 10 seeds plus 10 active seeds, 1,000 particles, 720 s simulated each:
#   simloc sweep scenarios/sweeps/active_fig3.yaml --out runs/sweeps/active_fig3 --jobs 2
# The reduced run docs/active.md reports is active_fig3_fast.yaml.
name: active_fig3
scenarios: [campus_tracking]
configurations:
  - {name: passive_up15, set: {localizer.algorithm.tilt_deg: -15}}
  - {name: passive_up10, set: {localizer.algorithm.tilt_deg: -10}}
  - {name: passive_up5, set: {localizer.algorithm.tilt_deg: -5}}
  - {name: passive_0, set: {localizer.algorithm.tilt_deg: 0}}
  - {name: passive_down3, set: {localizer.algorithm.tilt_deg: 3}}
  - {name: passive_down5, set: {localizer.algorithm.tilt_deg: 5}}
  - {name: passive_down8, set: {localizer.algorithm.tilt_deg: 8}}
  - {name: passive_down10, set: {localizer.algorithm.tilt_deg: 10}}
  - {name: passive_down15, set: {localizer.algorithm.tilt_deg: 15}}
seeds: 1-10
timeout_s: 14400
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
comparisons:
  - {a: passive_0, b: passive_down5, metric: position_error_mean_m}
  - {a: passive_0, b: passive_down10, metric: position_error_mean_m}
