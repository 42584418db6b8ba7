# Active-MCL paper, Fig. 3 (the active line) and the histogram of chosen tilts: the active policy's tracking runs
# on the campus loop, the same seeds as active_fig3.yaml's passive tilts. Tilt sign: positive is DOWN.
#   simloc sweep scenarios/sweeps/active_fig3_active.yaml --out runs/sweeps/active_fig3_active --jobs 2
name: active_fig3_active
scenarios: [campus_active_tracking]
seeds: 1-10
timeout_s: 14400
metrics:
  position_error_mean_m: position_error_m.mean
  position_error_max_m: position_error_m.max
  yaw_error_mean_deg: yaw_error_deg.mean
histograms:
  tilt_chosen_deg: per_update[].tilt_chosen_deg
