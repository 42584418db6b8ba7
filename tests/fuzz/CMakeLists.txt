# libFuzzer targets (issue 14), built only by the `fuzz` preset (clang, SIMLOC_FUZZ=ON: the libraries carry
# -fsanitize=fuzzer-no-link,address,undefined, the targets link -fsanitize=fuzzer). scripts/fuzz runs them;
# the ctest label `fuzz` runs each for a short bounded time (FUZZ_TEST_SECONDS).
set(SIMLOC_FUZZ_TEST_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest -L fuzz")

find_package(ZLIB REQUIRED)  # the map target recomputes checksums

add_custom_target(simloc_fuzz_targets)
function(simloc_fuzz_target name)
  add_executable(fuzz_${name} ${name}_fuzz.cc)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_compile_definitions(fuzz_${name} PRIVATE SIMLOC_DATA_DIR="${SIMLOC_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(simloc_fuzz_targets fuzz_${name})
  add_test(NAME fuzz.${name}
           COMMAND ${SIMLOC_SOURCE_DIR}/scripts/fuzz --no-build --build-dir ${CMAKE_BINARY_DIR} ${name}
                   ${SIMLOC_FUZZ_TEST_SECONDS})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

simloc_fuzz_target(world_loader simloc_sim_world)
simloc_fuzz_target(robot_loader simloc_sim_robot)
simloc_fuzz_target(scenario_loader simloc_sim_scenario simloc_sim_sensors simloc_sim_evaluation)
simloc_fuzz_target(map_reader simloc_localizer_map ZLIB::ZLIB)
simloc_fuzz_target(dataset_loader simloc_sim_recording)
