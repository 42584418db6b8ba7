# campus_active_kidnap on the MLS map built from a mapping run's own scans (`source: scans, scenario: campus_mapping`) instead
# of the exact geometry map: the map the active-MCL paper had (docs/active.md, the kidnap on the map from scans).
# Everything else, the teleport and the expectations too, is campus_active_kidnap's.
name: campus_active_kidnap_scans
world: campus
robot: pioneer2at
seed: 1
duration_s: 120
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
events:
  - {at_s: 60, teleport: {x: 12.0, y: -27.0, yaw_deg: 0, ahrs: carried}}   # the AHRS turns with the robot (docs/active.md, Kidnap)
localizer:
  map: {build: {kind: mls, source: scans, scenario: campus_mapping, cell_m: 0.1}}
  algorithm: {kind: active, gain: fast}   # 11 tilts -20 (up) .. +10 (down) deg in 3 deg steps
  particles: 1000
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  use_imu_attitude: true
  recovery:                 # kidnap recovery as in scenarios/faults/kidnap_campus.yaml (docs/localizer.md)
    particles: 40000
    radius_m: 25
    beam: {max_beams: 40, sigma_m: 0.5, log_likelihood_scale: 0.1}
    anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
expect:
  lost_after_event_s: {max: 20}
  recovered_within_s: {max: 30}   # seeds 1-9 measured 1.4-11.0 s (docs/active.md, Kidnap)
