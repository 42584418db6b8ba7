# Active MCL scenario tests (docs/active.md). The fast variants run by default; the full runs carry "long".
simloc_add_scenario_test(campus_active_tracking_fast campus_active_tracking_fast.yaml)
simloc_add_scenario_test(campus_active_global_fast campus_active_global_fast.yaml)
simloc_add_scenario_test(campus_active_tracking campus_active_tracking.yaml LONG)
simloc_add_scenario_test(campus_active_global campus_active_global.yaml LONG)
simloc_add_scenario_test(campus_active_kidnap campus_active_kidnap.yaml LONG)
