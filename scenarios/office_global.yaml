# Global localization in the office: 20,000 particles spread uniformly over the whole room (about 145 m^2,
# ~140 particles per m^2, any heading) on the exact MLS map at 0.05 m, while the robot drives the
# office_tour loop. Success is the COAG test: every particle within 1 m of the true position (R = 1.0) within
# 15 resampling steps. The room has repeated identical furniture and the same poster twice, so some seeds
# need the robot to drive before the symmetry breaks. KLD-sampling shrinks the set to >= 1,000 once converged.
# Tempered likelihood (sigma 0.3 m, log-likelihood x 0.1), annealed as in campus_global.yaml: each update
# scales the log-likelihood by the largest gain in [0.1, 10] that leaves ESS >= 30 % of N, so the first
# scans keep several hypotheses and the converged set gets the full-strength model; once the particles agree
# (x-y spread < 0.5 m) the localizer switches to the sharp tracking model, as campus_global.yaml.
name: office_global
world: office
robot: pioneer2at
seed: 1
duration_s: 60
controller:
  waypoints: {path: office_tour, speed_mps: 0.4, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, sweep: {from_deg: 10, to_deg: -20, rate_deg_s: 30}}
  particles: 20000
  init: {global: {region: [0, 0, 15.3, 9.5]}}
  noise: {beam: {sigma_m: 0.3, max_beams: 40, log_likelihood_scale: 0.1}}
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  kld: {min_particles: 1000}
  converged: {max_spread_m: 0.5}
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
  position_error_mean_converged_m: {max: 0.15}
