# The active runs of active_fig3_loop.yaml: campus_active_tracking (the whole loop, default gain settings,
# 11 tilts -20 (up) .. +10 (down) deg), the same 3 seeds (docs/active.md).
name: active_fig3_loop_active
scenarios: [campus_active_tracking]
configurations:
  - {name: active, set: {}}
seeds: 1-3
timeout_s: 28800
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
histograms:
  tilt_chosen_deg: per_update[].tilt_chosen_deg
