# Closed-loop scenario tests: each runs `simloc run` on a scenario file and passes when its expectations hold.
# Fast variants run by default; long and many-seed variants carry the "long" label.
# Labels and timeout of one scenario test: fast ones 15 min, long ones `long_timeout_s`.
function(simloc_label_scenario_test test long long_timeout_s)
  if(long)
    set_tests_properties(${test} PROPERTIES LABELS "long;scenario" TIMEOUT ${long_timeout_s})
  else()
    set_tests_properties(${test} PROPERTIES LABELS "scenario" TIMEOUT 900)
  endif()
endfunction()

function(simloc_add_scenario_test name scenario)
  cmake_parse_arguments(ARG "LONG" "" "ARGS" ${ARGN})
  add_test(NAME scenario.${name}
           COMMAND simloc run ${SIMLOC_SOURCE_DIR}/scenarios/${scenario}
                   --out ${CMAKE_BINARY_DIR}/scenario_runs/${name}
                   --junit ${CMAKE_BINARY_DIR}/scenario_runs/${name}/junit.xml ${ARG_ARGS})
  simloc_label_scenario_test(scenario.${name} "${ARG_LONG}" 7200)
endfunction()

# Success-rate check of one experiment: runs the scenario once per seed of SEEDS ("1-10", "1-3,7") and passes
# when at least MIN of them succeed (exit 0: every expectation held), printing each seed's outcome and the
# Wilson 95 % interval of the rate (success_rate.sh). So no seed is left out: a failing seed counts against the
# bound instead of being dropped from the list.
function(simloc_add_success_rate_test name scenario)
  cmake_parse_arguments(ARG "LONG" "SEEDS;MIN" "" ${ARGN})
  add_test(NAME scenario.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/success_rate.sh ${name} ${ARG_SEEDS} ${ARG_MIN} --
                   $<TARGET_FILE:simloc> run ${SIMLOC_SOURCE_DIR}/scenarios/${scenario}
                   --seed @SEED@ --out ${CMAKE_BINARY_DIR}/scenario_runs/${name}/seed@SEED@ --quiet)
  simloc_label_scenario_test(scenario.${name} "${ARG_LONG}" 36000)
endfunction()

# The rate logic itself, against a fake runner that fails chosen seeds.
add_test(NAME scenario_rate.logic COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/success_rate_test.sh)

include(${CMAKE_CURRENT_SOURCE_DIR}/scenarios.cmake OPTIONAL)

include(${CMAKE_CURRENT_SOURCE_DIR}/health.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/place.cmake)
