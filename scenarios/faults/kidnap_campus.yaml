# Fault: kidnapping on the campus loop (issue 14, Must show 2). Tracked as in campus_tracking_fast until at 30 s
# (the robot near x = -24 on the loop's south edge) the simulator puts the true robot down 19 m further along
# the same edge (x = -5, same heading); neither the localizer nor the odometry is told. The health signal must
# say `lost` within 5 s, and the kidnap recovery (docs/localizer.md, "Kidnap recovery") must bring the
# estimate back within 1 m, to stay, within 60 s: on `lost` 40,000 particles are drawn over the drivable ground
# within 25 m of the lost estimate (a 50 x 50 m square; the whole 195 x 146 m campus would need ~1M) and added
# to the 500, searched with the annealed, tempered model of campus_global_fast, and shrunk back to 500 once
# they agree. 10 seeds: scenarios/sweeps/kidnap_campus.yaml (scripts/experiments/kidnap_table.sh).
name: kidnap_campus
world: campus
robot: pioneer2at
seed: 1
duration_s: 90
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
  recovered_within_s: {max: 60}
