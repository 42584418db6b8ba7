# Global localization on the WHOLE campus as in the active-MCL paper's Fig. 4: 500,000 particles spread
# uniformly over the drivable ground of the whole 195 x 146 m map (every heading, both levels where the
# footbridge is), exact MLS map at 0.1 m, level laser (passive). Otherwise campus_global (the tempered,
# annealed global model, KLD-sampling down to >= 2,000 particles, the converged switch to the tracking
# model); 30 s, since Fig. 4 needs only the resampling steps until R settles. Success is the COAG test:
# every particle within 1 m of the truth within 15 resampling steps.
# Run by scripts/experiments/active_fig4.sh scenarios/sweeps/active_fig4_500k.yaml (docs/active.md).
name: campus_global_500k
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
  particles: 500000
  init: {global: {region: [-97.5, -73, 97.5, 73]}}
  noise: {beam: {max_beams: 40, sigma_m: 0.5, log_likelihood_scale: 0.1}}
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  kld: {min_particles: 2000}
  converged: {max_spread_m: 0.5}
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
  position_error_mean_converged_m: {max: 0.3}
