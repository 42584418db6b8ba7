# Moving obstacles on the campus: campus_tracking_fast's first ~50 m of the main loop in
# worlds/campus_people.yaml (five people: one walking ahead of the robot, two coming towards it beside its
# line, two crossing the south road in front of it). The people are not in the map (it is the campus's).
name: people_campus_fast
world: campus_people
robot: pioneer2at
seed: 1
duration_s: 90
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.1}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {max_beams: 40}}
expect:
  position_error_mean_m: {max: 0.3}
  yaw_error_mean_deg: {max: 2}
  converged_within_updates: {max: 20}
