# campus_global_fast on the MLS map built from a mapping run's own scans (`source: scans, scenario: campus_mapping`) instead
# of the exact geometry map: the map the active-MCL paper had (docs/active.md, Fig. 4 on the map from scans).
# Everything else, the expectations too, is campus_global_fast's.
name: campus_global_fast_scans
world: campus
robot: pioneer2at
seed: 1
duration_s: 30
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: scans, scenario: campus_mapping, cell_m: 0.1}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 20000
  init: {global: {region: [-55, -35, -25, -15]}}
  noise: {beam: {max_beams: 40, sigma_m: 0.5, log_likelihood_scale: 0.1}}
  kld: {min_particles: 1000}
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  converged: {max_spread_m: 0.5}
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
  position_error_mean_converged_m: {max: 0.3}
