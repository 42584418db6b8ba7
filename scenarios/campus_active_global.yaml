# Active MCL (docs/active.md) on campus_global: global localization with 100,000 particles over 120 x 80 m, the
# tilt chosen by expected information gain (11 tilts, 20 deg up to 10 deg down; positive tilt = down).
# Full-size experiment (Fig. 4, also 500,000 particles): scripts/experiments/active_fig4.sh.
name: campus_active_global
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
  algorithm: {kind: active, gain: fast}   # 11 tilts -20 (up) .. +10 (down) deg in 3 deg steps
  particles: 100000
  init: {global: {region: [-60, -40, 60, 40]}}
  noise: {beam: {max_beams: 40, sigma_m: 0.5, log_likelihood_scale: 0.1}}
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  kld: {min_particles: 2000}
  converged: {max_spread_m: 0.5}
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
  position_error_mean_converged_m: {max: 0.3}
