# Global localization on the campus: 100,000 particles spread uniformly over the drivable ground of the
# central 120 x 80 m (the area of the main loop and the buildings inside and around it, ~60 % of the
# 195 x 146 m map; every heading, both levels where the footbridge is), on the exact MLS map at 0.1 m. That is
# ~1.5 particles per m^2 of drivable ground, far fewer than the active-MCL paper's 500,000 over the whole map:
# the full map at that density would cost ~20 M rays per update, minutes per update on 2 cores with this
# map's ray caster. KLD-sampling shrinks the set to >= 2,000 particles once it has converged. Success is the
# COAG test: every particle within 1 m of the true position (R = 1.0) within 15 resampling steps.
# Tempered likelihood (sigma 0.5 m, log-likelihood x 0.1): with the tracking model (sigma 0.2 m) one scan
# leaves a single surviving hypothesis, often 1-2 m off, and KLD then shrinks the set around it.
# Measured (docs/localizer.md): success for seeds 1 and 2; seed 3 reaches R = 1.0 one resampling step late.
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
  kld: {min_particles: 2000}
expect:
  global_success: {equals: true}
  converged_within_updates: {max: 15}
  position_error_mean_converged_m: {max: 0.3}
