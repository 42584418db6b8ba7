# Global localization in the office (the coarse-to-fine paper's Fig. 5 set-up), method: the plain particle filter (today's passive MCL).
# As in the paper: 1,000 particles uniform over the room, the robot at 0.25 m/s, a level 2-D scan (tilt 0).
# Same route, seeds, map and beam model as office_pf_global / office_mixture_global / office_c2f_global, so the
# three differ only in the method. Fast CI variant: the first 40 s. Results: docs/place_recognition.md.
name: office_pf_global_fast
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
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 1000
  init: {global: {region: [0, 0, 15.3, 9.5]}}
  noise: {beam: {sigma_m: 0.3, max_beams: 40, log_likelihood_scale: 0.1}}
  anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
  converged: {max_spread_m: 0.5}
expect:
  # The plain particle filter is the baseline that fails: it settles on a wrong place of the office on 9 of 20
  # seeds, seed 1 among them (docs/place_recognition.md, Fig. 5), so it gets no accuracy bound here; the
  # sweep over seeds (scripts/experiments/place_global.sh) is where its success rate is judged.
  updates: {min: 10}
