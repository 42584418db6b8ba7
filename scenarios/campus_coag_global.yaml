# COAG global localization (the COAG paper, Section 4.2) on the campus aerial elevation map: 100,000 samples
# spread over the drivable ground of the central 120 x 80 m (as campus_global), every heading; each half-sweep
# of the laser (0 to 45 deg up at 30 deg/s) is one update scoring its CO and PCO features with the paper's beam
# model. Success is the paper's: every particle within 1 m of the true position (R = 1.0) within 15
# resampling steps. The same annealing and KLD as campus_global, so the comparison with
# campus_unclassified_global differs only in the beams. Figures: docs/coag.md.
name: campus_coag_global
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
  # beam_point: nearest (the paper's point): on seed 1 run_lowest left R at 0 here (docs/coag.md, "Global").
  # overhang_run_is_nco, min_co_run_points: the stricter PCO and CO tests (docs/coag.md, "Undersides and grazing ground").
  algorithm: {kind: coag, sweep: {from_deg: 0, to_deg: -45, rate_deg_s: 30}, coag: {classes: [CO, PCO], beam_point: nearest,
                                                                          overhang_run_is_nco: true, min_co_run_points: 2}}
  particles: 100000
  init: {global: {region: [-60, -40, 60, 40]}}
  noise: {beam: {preset: coag, log_likelihood_scale: 0.1}}  # as the tracking runs; max_gain 10 = the paper's model
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  kld: {min_particles: 2000}
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
