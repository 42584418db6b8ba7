# Fault: kidnapping on the office tour (issue 14, Must show 2). Tracked as in office_tracking_fast until at 20 s
# (the robot near x = 10.3 on the south aisle) the simulator puts the true robot back to x = 4.5 on the same
# aisle, facing the same way; neither the localizer nor the odometry is told. The health signal must say `lost`
# within 5 s, and the kidnap recovery (docs/localizer.md, "Kidnap recovery") must bring the estimate back within
# 1 m, to stay, within 60 s: on `lost` 5,000 particles are drawn over the whole room's drivable ground and added
# to the 500, searched with the annealed, tempered model of office_global_fast, and shrunk back to 500 once they
# agree. 10 seeds: scenarios/sweeps/kidnap_office.yaml (scripts/experiments/kidnap_table.sh).
name: kidnap_office
world: office
robot: pioneer2at
seed: 1
duration_s: 80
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
  recovered_within_s: {max: 60}
