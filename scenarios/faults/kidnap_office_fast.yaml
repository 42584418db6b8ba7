# CI variant of kidnap_office.yaml: 50 s (30 s after the kidnap), seed 1, the same localizer; recovery within 30 s.
name: kidnap_office_fast
world: office
robot: pioneer2at
seed: 1
duration_s: 50
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
events:
  - {at_s: 20, teleport: {x: 4.5, y: 2.0, yaw_deg: 0}}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1, max_beams: 40}}
  recovery:
    particles: 5000
    region: [0, 0, 15.3, 9.5]
    beam: {sigma_m: 0.3, max_beams: 30, log_likelihood_scale: 0.1}
    anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
expect:
  lost_after_event_s: {max: 5}
  recovered_within_s: {max: 30}
