# Kidnapping (issue 14, Must show 2; docs/reliability.md, "Kidnapping"): scenarios/faults/kidnap_office.yaml over
# seeds 1-10. A run succeeds when its expectations hold: `lost` within 5 s of the teleport and the estimate back
# within 1 m, to stay, within 60 s. Every seed is reported (results.csv); the bound is 8 of 10.
#   scripts/experiments/kidnap_table.sh   (both sweeps, then the per-seed table)
name: kidnap_office
scenarios: [../faults/kidnap_office.yaml]
configurations:
  - {name: recovery, set: {}}
seeds: 1-10
timeout_s: 7200
metrics:
  lost_after_s: events[0].lost_after_s
  recovered_after_s: events[0].recovered_after_s
  tracking_after_s: events[0].tracking_after_s
  error_after_m: events[0].position_error_after_mean_m
  odometry_error_after_m: events[0].odometry_error_after_mean_m
expect:
  - {min_successes: 8}
