# CI variant of office_global: 5,000 particles over the whole room (~34 per m^2), 20 s of the tour.
# Tempered likelihood (sigma 0.3 m, log-likelihood x 0.1) so the first scans keep several hypotheses,
# annealed and switched to the tracking model once converged, as office_global.yaml.
name: office_global_fast
world: office
robot: pioneer2at
seed: 1
duration_s: 20
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 5000
  init: {global: {region: [0, 0, 15.3, 9.5]}}
  noise: {beam: {sigma_m: 0.3, max_beams: 30, log_likelihood_scale: 0.1}}
  kld: {min_particles: 500}
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  converged: {max_spread_m: 0.5}
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
  position_error_mean_converged_m: {max: 0.15}
