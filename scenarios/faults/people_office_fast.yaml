# Moving obstacles: the office tour tracked as in office_tracking_fast, in worlds/office_people.yaml (the office
# with four people walking: round the desks, across both rows of the tour ahead of the robot, beside its east
# column and along the tour ahead of it). The people are not in the map (it is the office's); the laser and
# the camera see them (issue 14, moving obstacles; the coarse-to-fine paper's populated office).
name: people_office_fast
world: office_people
robot: pioneer2at
seed: 1
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
duration_s: 40
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1, max_beams: 40}}
expect:
  position_error_mean_m: {max: 0.15}
  yaw_error_mean_deg: {max: 2}
  converged_within_updates: {max: 20}
