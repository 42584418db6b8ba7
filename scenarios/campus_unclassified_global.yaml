# The COAG paper's baseline "MCL/unclassified" for campus_coag_global: the same samples, region, map, model,
# annealing and KLD, with the laser at a fixed 0 deg tilt and up to 90 beams of the level scan per update
# (each 0.15 m / 0.1 rad of odometry). Figures: docs/coag.md.
name: campus_unclassified_global
world: campus
robot: pioneer2at
seed: 1
duration_s: 45
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: elevation, source: aerial, cell_m: 0.25}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 100000
  init: {global: {region: [-60, -40, 60, 40]}}
  noise: {beam: {preset: coag, max_beams: 90, log_likelihood_scale: 0.1}}  # as campus_coag_global
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  kld: {min_particles: 2000}
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
