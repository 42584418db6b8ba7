# Health test, symmetric place: a global start in sym_hall, whose layout is 180-degree symmetric about its
# centre except for one crate that the laser sees only through the east doorway (worlds/sym_hall.yaml). The
# robot drives the centre line eastwards from x = 10 and turns towards the crate at x = 15. Until the crate has
# been in view for a while the scans fit the true pose and its half-turn twin equally well, so the localizer
# must say `uncertain` (not `tracking`, not `lost`); once the twin has died out it must say `tracking` to the
# end. The route starts east of the centre: from x = 6 it crossed (9, 3), where a pose and its twin coincide in
# x-y (opposite yaw), and the status said `tracking` there for 7 updates. The likelihood is flat on purpose
# (sigma 0.5 m, log-likelihood x 0.02, 15,000 particles, no KLD, resampling at ESS < 30 %) so that both twins
# survive the symmetric stretch: with the office_global_fast settings the filter dropped one twin by chance
# within 2-3 s (seeds 1-5: the wrong one for seed 1), and then no status could know of it. Measured (seed 1,
# with the status of branch wt-b): share of particles within 1 m of the truth 0.4-0.8 until 14 s, 1.0 from
# 14.6 s; `uncertain` until 15.75 s, `tracking` from there to the end of the route (16.6 s, 3 updates);
# final error 0.13 m.
name: health_sym_hall_global
world: sym_hall
robot: pioneer2at
seed: 1
duration_s: 30
controller:
  waypoints: {path: hall_east, speed_mps: 0.4, lookahead_m: 0.8}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.05}}
  algorithm: {kind: passive, tilt_deg: 0}
  particles: 15000
  init: {global: {region: [0, 0, 18, 6]}}
  noise: {beam: {sigma_m: 0.5, max_beams: 30, log_likelihood_scale: 0.02}}
  resample_ess_fraction: 0.3
  kld: {enabled: false}
expect:
  first_tracking_s: {min: 10}   # the twin dies out at ~14.6 s
  status_share_lost: {max: 0.0}
  final_status_tracking: {equals: true}
  position_error_final_m: {max: 0.3}
  convergence_rate_final: {min: 0.95}
