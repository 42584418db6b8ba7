# Position tracking along the office_tour loop (15.3 x 9.5 m room, desks, shelves, cabinets) with 1,000
# particles on the exact MLS map at 0.05 m; the tilt sweeps from 10 deg down to 20 deg up like the
# office_tour scenario, requested by the localizer.
name: office_tracking
world: office
robot: pioneer2at
seed: 1
duration_s: 400
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 1000
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {sigma_m: 0.1}}
expect:
  position_error_mean_m: {max: 0.15}
  yaw_error_mean_deg: {max: 2}
  converged_within_updates: {max: 20}
