# Coarse-to-fine place recognition (issue 12, docs/place_recognition.md): the fast global-localization variants of
# the three methods on the same route and seed. The c2f one needs the office place database: the fixture
# place.database builds it (scripts/experiments/place_db.sh --only-sift --cached: a few minutes, skipped while
# the scenario, world, robot files and the simloc binary are unchanged).
add_test(NAME place.database
         COMMAND ${CMAKE_COMMAND} -E env SIMLOC=$<TARGET_FILE:simloc>
                 bash ${SIMLOC_SOURCE_DIR}/scripts/experiments/place_db.sh --only-sift --cached)
set_tests_properties(place.database PROPERTIES FIXTURES_SETUP place_db LABELS "scenario" TIMEOUT 3600)
simloc_add_scenario_test(office_pf_global_fast office_pf_global_fast.yaml)
simloc_add_scenario_test(office_mixture_global_fast office_mixture_global_fast.yaml)
simloc_add_scenario_test(office_c2f_global_fast office_c2f_global_fast.yaml)
set_tests_properties(scenario.office_c2f_global_fast PROPERTIES FIXTURES_REQUIRED place_db)
