# active_fig3.yaml on the MLS map built from a mapping run's scans (the scenarios' `_scans` twins:
# `map: {build: {kind: mls, source: scans, scenario: campus_mapping}}`, built on first use and cached), the map the
# active-MCL paper had; everything else is active_fig3.yaml's (docs/active.md). Tilt sign: positive tilts DOWN.
#   scripts/experiments/active_fig3.sh scenarios/sweeps/active_fig3_scans.yaml OUT   (with MAP_LABEL='MLS from scans')
name: active_fig3_scans
scenarios: [campus_tracking_scans]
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
