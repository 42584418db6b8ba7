# Coarse-to-fine paper, Fig. 5: global localization in the office, 1,000 particles, the plain particle filter,
# Mixture MCL and the camera's pointed particles (c2f), same seeds (docs/place_recognition.md). The c2f runs need
# the place database: scripts/experiments/place_db.sh first.
#   simloc sweep scenarios/sweeps/place_fig5.yaml --out runs/sweeps/place_fig5 --jobs 2
name: place_fig5
scenarios: [office_pf_global, office_mixture_global, office_c2f_global]
seeds: 1-20
timeout_s: 7200
metrics:
  position_error_mean_m: position_error_m.mean
  converged_after_update: converged_after_update
  global_success: global_success
curves:
  convergence_rate: per_update[].convergence_rate
comparisons:
  - {a: {scenario: office_c2f_global}, b: {scenario: office_pf_global}, metric: converged_after_update}
  - {a: {scenario: office_c2f_global}, b: {scenario: office_mixture_global}, metric: converged_after_update}
  - {a: {scenario: office_c2f_global}, b: {scenario: office_pf_global}, metric: position_error_mean_m}
