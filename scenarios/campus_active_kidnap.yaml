# Kidnapped robot on the campus loop with the active tilt policy (docs/active.md): tracking with 1,000
# particles, then at 60 s the robot (near x = -6) is put down 18 m further along the loop's south edge (same
# heading); the localizer is not told. With the kidnap recovery of scenarios/faults/kidnap_campus.yaml (on
# `lost`, 40,000 particles over the drivable ground within 25 m of the lost estimate, searched with the
# annealed, tempered model, shrunk back to 1,000 once they agree; docs/localizer.md) it has 60 s to get back to
# `tracking`. scripts/experiments/active_kidnap.sh runs it active and passive (campus_active_kidnap_passive),
# 10 seeds, and measures the time from the teleport to `tracking` again. Expectations: it says `lost` and recovers.
name: campus_active_kidnap
world: campus
robot: pioneer2at
seed: 1
duration_s: 120
controller:
  waypoints: {path: main_loop, speed_mps: 0.6, loop: true, laps: 1, lookahead_m: 1.2}
pan_tilt: {mode: localizer, tilt_deg: 0}
outputs: {points_ply: false, scans: false}
events:
  - {at_s: 60, teleport: {x: 12.0, y: -27.0, yaw_deg: 0, ahrs: carried}}   # the AHRS turns with the robot (docs/active.md, Kidnap)
localizer:
  map: {build: {kind: mls, source: geometry, cell_m: 0.1}}
  algorithm: {kind: active, gain: fast}   # 11 tilts -20 (up) .. +10 (down) deg in 3 deg steps
  particles: 1000
  init: {tracking: {sigma_xy_m: 0.3, sigma_yaw_deg: 5}}
  use_imu_attitude: true
  recovery:                 # kidnap recovery as in scenarios/faults/kidnap_campus.yaml (docs/localizer.md)
    particles: 40000
    radius_m: 25
    beam: {max_beams: 40, sigma_m: 0.5, log_likelihood_scale: 0.1}
    anneal: {min_gain: 0.1, max_gain: 10, ess_fraction: 0.3}
expect:
  lost_after_event_s: {max: 20}
  recovered_within_s: {max: 30}   # seeds 1-9 measured 1.4-11.0 s (docs/active.md, Kidnap)
