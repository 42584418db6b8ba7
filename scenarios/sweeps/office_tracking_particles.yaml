# 2 configurations x 10 seeds of the fast office tracking scenario: 200 against 500 particles.
# Run: simloc sweep scenarios/sweeps/office_tracking_particles.yaml --out runs/sweeps/office_tracking_particles --jobs 2
name: office_tracking_particles
scenarios: [office_tracking_fast]
grid:
  localizer.particles: [200, 500]
seeds: 1-10
timeout_s: 900
metrics:
  position_error_mean_m: position_error_m.mean
  yaw_error_mean_deg: yaw_error_deg.mean
  converged_after_update: converged_after_update
curves:
  convergence_rate: per_update[].convergence_rate
histograms:
  position_error_final_m: position_error_m.final
comparisons:
  - {a: {localizer.particles: 200}, b: {localizer.particles: 500}, metric: position_error_mean_m}
