# COAG scenario tests (docs/coag.md). Default: COAG and the unclassified baseline tracking on the aerial map
# (fast variants), and COAG on the exact MLS map (the control). The global runs and the full-length tracking
# carry the "long" label as the experiments they belong to.
simloc_add_scenario_test(campus_coag_tracking_mls_fast campus_coag_tracking_mls_fast.yaml)
simloc_add_scenario_test(campus_coag_tracking_fast campus_coag_tracking_fast.yaml)
simloc_add_scenario_test(campus_unclassified_tracking_fast campus_unclassified_tracking_fast.yaml)
simloc_add_scenario_test(campus_unclassified_tracking campus_unclassified_tracking.yaml LONG)
simloc_add_scenario_test(campus_coag_global_fast campus_coag_global_fast.yaml LONG)
simloc_add_scenario_test(campus_coag_tracking campus_coag_tracking.yaml LONG)
simloc_add_scenario_test(campus_coag_global campus_coag_global.yaml LONG)
