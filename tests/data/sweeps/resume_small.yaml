# Small sweep of the resume and Slurm tests: 2 configurations x 3 seeds, 10 s of the office tracking scenario.
name: resume_small
scenarios: [office_tracking_fast]
configurations:
  - {name: short, set: {duration_s: 10}}
grid:
  localizer.particles: [200, 500]
seeds: 1-3
timeout_s: 600
metrics:
  position_error_mean_m: position_error_m.mean
  converged_after_update: converged_after_update
curves:
  convergence_rate: per_update[].convergence_rate
histograms:
  position_error_final_m: position_error_m.final
comparisons:
  - {a: {localizer.particles: 200}, b: {localizer.particles: 500}, metric: position_error_mean_m}
