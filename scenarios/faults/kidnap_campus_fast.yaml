# CI variant of kidnap_campus.yaml: 60 s (30 s after the kidnap), seed 1, the same localizer; recovery within 30 s.
name: kidnap_campus_fast
world: campus
robot: pioneer2at
seed: 1
duration_s: 60
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
events:
  - {at_s: 30, teleport: {x: -5.0, y: -27.0, yaw_deg: 0}}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.1}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {max_beams: 40}}
  recovery:
    particles: 40000
    radius_m: 25
    beam: {max_beams: 40, sigma_m: 0.5, log_likelihood_scale: 0.1}
    anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
expect:
  lost_after_event_s: {max: 5}
  recovered_within_s: {max: 30}
