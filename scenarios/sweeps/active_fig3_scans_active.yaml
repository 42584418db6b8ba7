# active_fig3_active.yaml on the MLS map built from a mapping run's scans (the scenarios' `_scans` twins:
# `map: {build: {kind: mls, source: scans, scenario: campus_mapping}}`, built on first use and cached), the map the
# active-MCL paper had; everything else is active_fig3_active.yaml's (docs/active.md). Tilt sign: positive tilts DOWN.
#   scripts/experiments/active_fig3.sh scenarios/sweeps/active_fig3_scans.yaml OUT   (with MAP_LABEL='MLS from scans')
name: active_fig3_scans_active
scenarios: [campus_active_tracking_scans]
configurations:
  - {name: active, set: {}}
seeds: 1-10
timeout_s: 28800
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
histograms:
  tilt_chosen_deg: per_update[].tilt_chosen_deg
