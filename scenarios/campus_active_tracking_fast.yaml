# CI variant of campus_active_tracking: campus_tracking_fast (first ~50 m, 500 particles, 40 beams per update)
# with the active tilt policy (docs/active.md). Expectations are those of the passive run; seed 1 measured
# 0.036 m mean error with active (attitude: shared; 0.043 m with attitude: particles) against 0.042 m passive
# at level tilt (docs/active.md).
name: campus_active_tracking_fast
world: campus
robot: pioneer2at
seed: 1
duration_s: 90
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.1}}
  # 11 tilts -20 (up) .. +10 (down) deg in 3 deg steps; fewer casts than the defaults (30 beams, 16 sources,
  # 256 casting poses) so that the CI run stays short.
  algorithm: {kind: active, gain: fast, beams_per_action: 15, max_source_clusters: 8, particle_casts: 64}
  particles: 500
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  noise: {beam: {max_beams: 40}}
expect:
  position_error_mean_m: {max: 0.3}
  yaw_error_mean_deg: {max: 2}
  converged_within_updates: {max: 20}
