# The active runs of active_fig4_500k.yaml (campus_active_global_500k: whole campus, 500,000 particles, default gain settings; positive tilts the beam DOWN), the same seeds;
# scripts/experiments/active_fig4.sh scenarios/sweeps/active_fig4_500k.yaml runs both sweeps, then the Fig. 4 view.
name: active_fig4_500k_active
scenarios: [campus_active_global_500k]
configurations:
  - {name: active, set: {}}
seeds: 1-5
timeout_s: 36000
metrics:
  global_success: global_success
  success_update: success_update
  converged_after_update: converged_after_update
  position_error_mean_converged_m: position_error_m.mean_converged
curves:
  convergence_rate: per_update[].convergence_rate
histograms:
  tilt_chosen_deg: per_update[].tilt_chosen_deg
