# COAG scenario tests (docs/coag.md). Default: the COAG MCL on the exact MLS map (the control), which tracks.
# The aerial-map COAG and unclassified scenarios do not track yet (docs/coag.md, "Closed-loop runs"), so they are
# not in the default run; they carry the "long" label as the experiments they belong to.
simloc_add_scenario_test(campus_coag_tracking_mls_fast campus_coag_tracking_mls_fast.yaml)
simloc_add_scenario_test(campus_coag_tracking_fast campus_coag_tracking_fast.yaml LONG)
simloc_add_scenario_test(campus_coag_global_fast campus_coag_global_fast.yaml LONG)
simloc_add_scenario_test(campus_coag_tracking campus_coag_tracking.yaml LONG)
simloc_add_scenario_test(campus_coag_global campus_coag_global.yaml LONG)
