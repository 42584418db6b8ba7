# CI variant of campus_coag_global: 20,000 samples over a 30 x 20 m region around the start of the main loop,
# 30 s of driving (20 half-sweeps). Same map, sweep, classes, model, annealing and KLD.
name: campus_coag_global_fast
world: campus
robot: pioneer2at
seed: 1
duration_s: 30
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: elevation, source: aerial, cell_m: 0.25}}
  # beam_point: nearest (the paper's point): on seed 1 run_lowest left R at 0 here (docs/coag.md, "Global").
  # overhang_run_is_nco, min_co_run_points: the stricter PCO and CO tests (docs/coag.md, "Undersides and grazing ground").
  algorithm: {kind: coag, sweep: {from_deg: 0, to_deg: -45, rate_deg_s: 30}, coag: {classes: [CO, PCO], beam_point: nearest,
                                                                          overhang_run_is_nco: true, min_co_run_points: 2}}
  particles: 20000
  init: {global: {region: [-55, -35, -25, -15]}}
  noise: {beam: {preset: coag, log_likelihood_scale: 0.1}}  # as the tracking runs; max_gain 10 = the paper's model
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  kld: {min_particles: 1000}
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
