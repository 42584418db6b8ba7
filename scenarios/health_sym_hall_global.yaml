# Health test, symmetric place: a global start in sym_hall, whose layout is 180-degree symmetric about its
# centre except for one crate that the laser sees only through the east doorway (worlds/sym_hall.yaml). The
# robot drives the centre line eastwards from x = 6 and turns towards the crate at x = 15. Until the crate comes
# into view (x ~ 11, t ~ 12 s) the scans fit the true pose and its half-turn equally well, so the localizer must
# say `uncertain` (not `tracking`, not `lost`); once the crate is in view it must settle on the true pose and say
# `tracking` to the end. The likelihood is flat on purpose (sigma 0.5 m, log-likelihood x 0.02, 15,000
# particles, no KLD, resampling at ESS < 30 %) so that both twins survive the symmetric stretch: with the
# office_global_fast settings the filter dropped one twin by chance within 2-3 s (seeds 1-5: the wrong one for
# seed 1), and then no status could know of it. Measured (share of particles within 1 m of the truth, seeds
# 1-3, before the last leg was lengthened to y = 5): 0.4-0.9 until 15 s, >= 0.99 from 23-24 s; seed 1 now:
# 0.38-0.73 until 22 s, 0.99 from 23 s to the end of the route at 26.6 s, final error 0.13 m.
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
  first_tracking_s: {min: 10}
  status_share_lost: {max: 0.0}
  final_status_tracking: {equals: true}
  position_error_final_m: {max: 0.3}
  convergence_rate_final: {min: 0.95}
