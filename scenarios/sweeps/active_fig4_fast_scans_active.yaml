# The active runs of active_fig4_fast.yaml (campus_active_global_fast, default gain settings; positive tilts the beam DOWN), the same seeds;
# scripts/experiments/active_fig4.sh scenarios/sweeps/active_fig4_fast_scans.yaml runs both sweeps, then the Fig. 4 view.
name: active_fig4_fast_scans_active
scenarios: [campus_active_global_fast_scans]
configurations:
  - {name: active, set: {localizer.algorithm.beams_per_action: 30, localizer.algorithm.max_source_clusters: 16, localizer.algorithm.particle_casts: 96}}
seeds: 1-20
timeout_s: 3600
metrics:
  global_success: global_success
  success_update: success_update
  converged_after_update: converged_after_update
  position_error_mean_converged_m: position_error_m.mean_converged
curves:
  convergence_rate: per_update[].convergence_rate
histograms:
  tilt_chosen_deg: per_update[].tilt_chosen_deg
