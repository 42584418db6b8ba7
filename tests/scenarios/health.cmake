# Health scenario tests (issue 9 section 3): the localizer must know when it is wrong. Each runs `simloc run` and
# passes when the scenario's `expect:` entries on the localizer's own status hold (each under 40 s here):
#   health_wrong_map        office scans, sym_hall map: `lost` within 5 updates, lost at the end
#   health_kidnap           office tour, robot teleported back 6 m at 20 s: `lost` within 5 updates of it
#   health_sym_hall_global  global start in the symmetric hall: not `tracking` before 10 s, `tracking` at the end
#   health_campus_tracking  the first 90 s of campus_tracking.yaml: `tracking` from update 10 on, never `lost`
# (the whole loop with the same expectations is scenario.campus_tracking, label long, in scenarios.cmake).
#
# They need the localizer's status (PoseEstimate::status, branch wt-b "Health:", merged here).
set(SIMLOC_HEALTH_LABELS "scenario;health")
simloc_add_scenario_test(health_wrong_map health_wrong_map.yaml)
simloc_add_scenario_test(health_kidnap health_kidnap.yaml)
simloc_add_scenario_test(health_sym_hall_global health_sym_hall_global.yaml)
simloc_add_scenario_test(health_campus_tracking campus_tracking.yaml ARGS --duration 90)
set_tests_properties(scenario.health_wrong_map scenario.health_kidnap scenario.health_sym_hall_global
                     scenario.health_campus_tracking PROPERTIES LABELS "${SIMLOC_HEALTH_LABELS}" TIMEOUT 900)
