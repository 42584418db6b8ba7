# Closed-loop scenario tests: each runs `simloc run` on a scenario file and passes when its expectations hold.
# Fast variants run by default; long and many-seed variants carry the "long" label.
function(simloc_add_scenario_test name scenario)
  cmake_parse_arguments(ARG "LONG" "" "ARGS" ${ARGN})
  add_test(NAME scenario.${name}
           COMMAND simloc run ${SIMLOC_SOURCE_DIR}/scenarios/${scenario}
                   --out ${CMAKE_BINARY_DIR}/scenario_runs/${name}
                   --junit ${CMAKE_BINARY_DIR}/scenario_runs/${name}/junit.xml ${ARG_ARGS})
  if(ARG_LONG)
    set_tests_properties(scenario.${name} PROPERTIES LABELS "long;scenario" TIMEOUT 7200)
  else()
    set_tests_properties(scenario.${name} PROPERTIES LABELS "scenario" TIMEOUT 900)
  endif()
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/scenarios.cmake OPTIONAL)

include(${CMAKE_CURRENT_SOURCE_DIR}/health.cmake)
