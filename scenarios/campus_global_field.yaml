# campus_global with a likelihood-field global start (docs/localizer.md, "Likelihood-field global start"): the
# same world, route, seed, 100,000 particles over the same 120 x 80 m region, the same tempered and annealed
# beam model, KLD and converged switch. Only the first updates differ: they weigh the particles with the
# endpoint model on a 3-D distance field of the map (0.2 m voxels, distances to 2 m, ~78 MB for the campus,
# built at start in ~5 CPU s), one lookup per beam instead of a ray walk (500,000 particles: ~10x less CPU
# per update than the beam model, `simloc bench mcl`). Its sigma, scale and 40-beam budget are the beam
# model's. Once the weighted x-y spread of the particles is below 2 m, or after 3 updates, the localizer
# switches to the beam model (which sees through no walls) and from there on runs as campus_global.
# Success rate against campus_global over the same seeds: docs/benchmarks.md.
name: campus_global_field
world: campus
robot: pioneer2at
seed: 1
duration_s: 60
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.1}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 100000
  init: {global: {region: [-60, -40, 60, 40]}}
  noise: {beam: {max_beams: 40, sigma_m: 0.5, log_likelihood_scale: 0.1}}
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  kld: {min_particles: 2000}
  converged: {max_spread_m: 0.5}
  field_start: {max_spread_m: 2.0, max_updates: 3, sigma_m: 0.5, log_likelihood_scale: 0.1, max_beams: 40}
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
  position_error_mean_converged_m: {max: 0.3}
