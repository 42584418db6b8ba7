# On the MLS map from campus_mapping's scans (the _scans scenarios); the exact-map twin is active_kidnap.yaml.
# Kidnapped robot (docs/active.md), the passive runs: campus_active_kidnap_passive (1,000 particles, level laser,
# teleported at 60 s), 10 seeds; the active runs are active_kidnap_active.yaml.
#   scripts/experiments/active_kidnap.sh   (runs both, then the recovery times and the Welch t-test)
name: active_kidnap_scans
scenarios: [campus_active_kidnap_passive_scans]
configurations:
  - {name: passive, set: {}}
seeds: 1-10
timeout_s: 14400
metrics:
  lost_after_event_s: lost_after_event_s
  position_error_mean_m: position_error_m.mean
