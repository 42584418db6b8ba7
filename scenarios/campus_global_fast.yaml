# CI variant of campus_global: 20,000 particles over a 30 x 20 m region around the start of the main loop
# (~33 per m^2), 30 s of driving. A much easier problem than campus_global; it checks the machinery.
# Tempered likelihood (sigma 0.5 m, log-likelihood x 0.1): with the tracking model (sigma 0.2 m) one scan
# leaves a single surviving hypothesis, often 1-2 m off, and KLD then shrinks the set around it. Annealed and
# switched to the tracking model once converged, as campus_global (seeds 1-8: 8 successes; 6 with neither).
name: campus_global_fast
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
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
  position_error_mean_converged_m: {max: 0.3}
