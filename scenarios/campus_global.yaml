# Global localization on the campus: 100,000 particles spread uniformly over the drivable ground of the
# central 120 x 80 m (the area of the main loop and the buildings inside and around it, ~60 % of the
# 195 x 146 m map; every heading, both levels where the footbridge is), on the exact MLS map at 0.1 m. That is
# ~1.5 particles per m^2 of drivable ground, far fewer than the active-MCL paper's 500,000 over the whole map:
# the full map at that density would cost ~20 M rays per update, minutes per update on 2 cores with this
# map's ray caster. KLD-sampling shrinks the set to >= 2,000 particles once it has converged. Success is the
# COAG test: every particle within 1 m of the true position (R = 1.0) within 15 resampling steps.
# Tempered likelihood (sigma 0.5 m, log-likelihood x 0.1), annealed: each update scales the log-likelihood
# by the largest gain in [0.1, 10] that leaves ESS >= 30 % of N (the annealed particle filter's survival
# rate). On the uniform start one scan even at x 0.1 left ~2 survivors, often ~1 m off, so the gain drops and
# 30 % survive each step; once the set has concentrated, the gain rises towards 10 (the full-strength
# sigma 0.5 m model), which removes the thin tail beyond 1 m that plain tempering kept.
# Once the particles agree (weighted x-y spread < 0.5 m), the localizer switches to the sharp tracking model
# (sigma 0.2 m, full strength, no annealing), which pulls the cloud's last 1 m tail in.
# Success is decided within the first 15 resampling steps (~4 s of driving); the 60 s measure the converged
# error. Measured (docs/localizer.md): success in 10 of seeds 1-10 and 14 of 1-15 (seed 14 converges ~1 m
# off and walks in too late); without the switch 8 of 10 and 13 of 15.
name: campus_global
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
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
  position_error_mean_converged_m: {max: 0.3}
