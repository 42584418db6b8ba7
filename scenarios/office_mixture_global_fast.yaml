# Global localization in the office (the coarse-to-fine paper's Fig. 5 set-up), method: Mixture MCL (Thrun et al. 2001): after every update 10 % of the particles are drawn from the sensor model's dual, a 0.25 m x 15 deg pose grid scored against the scan (localizer/mcl/mixture_mcl_localizer.h).
# As in the paper: 1,000 particles uniform over the room, the robot at 0.25 m/s, a level 2-D scan (tilt 0).
# Same route, seeds, map and beam model as office_pf_global / office_mixture_global / office_c2f_global, so the
# three differ only in the method. Fast CI variant: the first 40 s. Results: docs/place_recognition.md.
name: office_mixture_global_fast
world: office
robot: pioneer2at
seed: 1
duration_s: 40
controller:
  waypoints: {path: office_tour, speed_mps: 0.25, loop: true, laps: 1, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
sensors:
  camera: {rate_hz: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: mixture, tilt_deg: 0, mixture: {phi: 0.1}}
  particles: 1000
  init: {global: {region: [0, 0, 15.3, 9.5]}}
  noise: {beam: {sigma_m: 0.3, max_beams: 40, log_likelihood_scale: 0.1}}
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  converged: {max_spread_m: 0.5}
expect:
  updates: {min: 10}
  # seed 1: converged after update 3, 0.038 m mean error once converged; 20 of 20 seeds converge, 4 of them
  # only after 58-63 updates (docs/place_recognition.md, Fig. 5)
  global_success: {equals: true}
  converged_within_updates: {max: 15}
  position_error_mean_converged_m: {max: 0.15}
