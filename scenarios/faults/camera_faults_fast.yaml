# Faults: the camera blacked out for 5 s, then overexposed (x4) for 5 s, while it takes a picture every second.
# The laser localizer does not use the camera: the faults must not touch its estimate (and the run completes).
name: camera_faults_fast
world: office
robot: pioneer2at
seed: 1
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
duration_s: 40
sensors:
  camera: {rate_hz: 1, width: 160, height: 120}
events:
  - {at_s: 10, duration_s: 5, camera_blackout: {}}
  - {at_s: 20, duration_s: 5, camera_overexposure: {gain: 4}}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1, max_beams: 40}}
expect:
  position_error_mean_m: {max: 0.15}
