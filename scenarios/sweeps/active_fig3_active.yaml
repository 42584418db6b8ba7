# The active line and chosen-tilt histogram of active_fig3.yaml (docs/active.md): campus_active_tracking, the default action set
# (11 tilts, 20 deg up (-20) to 10 deg down (+10) in 3 deg steps; positive tilts the beam DOWN), the same seeds.
#   scripts/experiments/active_fig3.sh scenarios/sweeps/active_fig3.yaml   (runs both sweeps, then the Fig. 3 view)
name: active_fig3_active
scenarios: [campus_active_tracking]
configurations:
  - {name: active, set: {}}
seeds: 1-10
timeout_s: 28800
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
histograms:
  tilt_chosen_deg: per_update[].tilt_chosen_deg
