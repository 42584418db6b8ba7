# Kidnapped robot in the office (docs/place_recognition.md), method kind {kind: mixture, tilt_deg: 0, mixture: {phi: 0.1}}: tracking from the start pose
# with 1,000 particles, the robot at 0.25 m/s on the office_tour loop, teleported at 40 s from near the
# south-east corner back to (4.5, 2.0) (8 m, the odometry does not see it). Same set-up for pf, mixture and c2f;
# scripts/experiments/place_kidnap.sh measures the time to recover.
name: office_mixture_kidnap
world: office
robot: pioneer2at
seed: 1
duration_s: 100
controller:
  waypoints: {path: office_tour, speed_mps: 0.25, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
sensors:
  camera: {rate_hz: 0}
outputs: {points_ply: false, scans: false}
events:
  - {at_s: 40, teleport: {x: 4.5, y: 2.0, yaw_deg: 0}}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: mixture, tilt_deg: 0, mixture: {phi: 0.1}}
  particles: 1000
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.3, max_beams: 40, log_likelihood_scale: 0.1}}
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
expect:
  updates: {min: 10}
