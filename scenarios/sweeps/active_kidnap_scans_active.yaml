# On the MLS map from campus_mapping's scans (the _scans scenarios); the exact-map twin is active_kidnap_active.yaml.
# Kidnapped robot, the active runs (docs/active.md): campus_active_kidnap (1,000 particles, teleported at 60 s), the passive level
# laser against the active policy, 10 seeds. Tilt sign: positive tilts the beam DOWN.
#   scripts/experiments/active_kidnap.sh   (runs this, then the recovery times and the Welch t-test)
name: active_kidnap_scans_active
scenarios: [campus_active_kidnap_scans]
configurations:
  - {name: active, set: {}}
seeds: 1-10
timeout_s: 14400
metrics:
  lost_after_event_s: lost_after_event_s
  position_error_mean_m: position_error_m.mean
histograms:
  tilt_chosen_deg: per_update[].tilt_chosen_deg
