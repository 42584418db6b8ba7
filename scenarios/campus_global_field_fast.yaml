# CI variant of campus_global_field: campus_global_fast (20,000 particles over 30 x 20 m, 30 s) with the
# likelihood-field global start of campus_global_field (switch to the beam model below 2 m spread or after 3
# updates).
name: campus_global_field_fast
world: campus
robot: pioneer2at
seed: 1
duration_s: 30
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.1}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 20000
  init: {global: {region: [-55, -35, -25, -15]}}
  noise: {beam: {max_beams: 40, sigma_m: 0.5, log_likelihood_scale: 0.1}}
  kld: {min_particles: 1000}
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  converged: {max_spread_m: 0.5}
  field_start: {max_spread_m: 2.0, max_updates: 3, sigma_m: 0.5, log_likelihood_scale: 0.1, max_beams: 40}
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
  position_error_mean_converged_m: {max: 0.3}
