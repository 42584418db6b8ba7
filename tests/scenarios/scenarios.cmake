# Closed-loop MCL scenario tests (helpers in tests/scenarios/CMakeLists.txt). The fast variants run by default
# (each well under 2 minutes once the maps are cached); the full experiments carry the "long" label: ctest -L long.

# Fast: short routes, fewer particles.
simloc_add_scenario_test(campus_tracking_fast campus_tracking_fast.yaml)
simloc_add_scenario_test(office_tracking_fast office_tracking_fast.yaml)
simloc_add_scenario_test(campus_global_fast campus_global_fast.yaml)
simloc_add_scenario_test(campus_global_field_fast campus_global_field_fast.yaml)
simloc_add_scenario_test(campus_tracking_field_fast campus_tracking_field_fast.yaml)
simloc_add_scenario_test(office_global_fast office_global_fast.yaml)
# Fast: the success-rate mechanism itself, a sweep of two seeds of a fast scenario (a few seconds per seed).
simloc_add_sweep_test(office_global_fast_rate)

# Long: every seed of the docs/localizer.md tables, one success-rate sweep per experiment
# (scenarios/sweeps/*_rate.yaml), so no seed is left out. MIN (the sweep's min_successes) is the documented
# rate's Wilson 95 % lower bound times the seed count, rounded up: the check fails when the rate falls
# significantly below what the docs claim (10 of 10 -> 72 % -> 8; 14 of 15 -> 70 % -> 11; 2 of 2 -> 34 % -> 1).
simloc_add_sweep_test(campus_tracking_rate LONG JOBS 2)
simloc_add_sweep_test(office_tracking_rate LONG JOBS 2)
simloc_add_sweep_test(office_global_rate LONG JOBS 2)
simloc_add_sweep_test(campus_global_rate LONG JOBS 2)
simloc_add_sweep_test(campus_global_field_rate LONG JOBS 2)
# Long: beam against likelihood-field model over campus_tracking's seeds 2-11 (docs/benchmarks.md, session 10);
# it has no min_successes bound: it runs the comparison, and fails only on a crashed or broken run.
simloc_add_sweep_test(campus_tracking_field_vs_beam LONG JOBS 2)
