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
                   --junit ${CMAKE_BINARY_DIR}/scenario_runs/${name}/junit.xml --force ${ARG_ARGS})
  simloc_label_scenario_test(scenario.${name} "${ARG_LONG}" 7200)
endfunction()

# Success-rate check of one experiment as a sweep (scenarios/sweeps/NAME.yaml, docs/sweeps.md): every seed of
# the file is run, each one's outcome, the rate and its Wilson 95 % interval are printed, and the sweep's
# `expect: - {min_successes: MIN}` bound decides (exit 1 below it, or when a run crashed or timed out). So no
# seed is left out: a failing seed counts against the bound instead of being dropped from the list. The output
# folder is emptied first, so a test never resumes an earlier build's runs.
function(simloc_add_sweep_test name)
  cmake_parse_arguments(ARG "LONG" "JOBS" "" ${ARGN})
  if(NOT ARG_JOBS)
    set(ARG_JOBS 1)
  endif()
  set(out ${CMAKE_BINARY_DIR}/sweep_runs/${name})
  add_test(NAME scenario.${name}
           COMMAND bash -c "rm -rf \"$1\" && exec \"$2\" sweep \"$3\" --out \"$1\" --jobs $4" _ ${out}
                   $<TARGET_FILE:simloc> ${SIMLOC_SOURCE_DIR}/scenarios/sweeps/${name}.yaml ${ARG_JOBS})
  simloc_label_scenario_test(scenario.${name} "${ARG_LONG}" 36000)
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/scenarios.cmake OPTIONAL)

include(${CMAKE_CURRENT_SOURCE_DIR}/health.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/coag.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/active.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/place.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/faults.cmake)
