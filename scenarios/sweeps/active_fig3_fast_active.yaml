# The active line and chosen-tilt histogram of active_fig3_fast.yaml (docs/active.md): campus_active_tracking_fast, the default action set
# (11 tilts, 20 deg up (-20) to 10 deg down (+10) in 3 deg steps; positive tilts the beam DOWN), the same seeds.
#   scripts/experiments/active_fig3.sh scenarios/sweeps/active_fig3_fast.yaml   (runs both sweeps, then the Fig. 3 view)
name: active_fig3_fast_active
scenarios: [campus_active_tracking_fast]
configurations:
  - {name: active, set: {localizer.algorithm.beams_per_action: 30, localizer.algorithm.max_source_clusters: 16, localizer.algorithm.particle_casts: 96, localizer.particles: 1000}}
seeds: 1-10
timeout_s: 7200
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
histograms:
  tilt_chosen_deg: per_update[].tilt_chosen_deg
