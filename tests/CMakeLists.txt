# Unit tests: one executable per tests/<module>/<concept>_test.cc, so each concept builds and runs on its own.
# Closed-loop scenario tests live in tests/scenarios.
include(GoogleTest)

function(simloc_add_unit_tests dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  foreach(source ${sources})
    get_filename_component(stem ${source} NAME_WE)
    set(target ${dir}_${stem})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
    target_compile_definitions(${target} PRIVATE SIMLOC_DATA_DIR="${SIMLOC_SOURCE_DIR}"
                               SIMLOC_BINARY="$<TARGET_FILE:simloc>")
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endforeach()
endfunction()

simloc_add_unit_tests(localizer simloc_localizer)
simloc_add_unit_tests(render simloc_render)
simloc_add_unit_tests(sim simloc_sim)
add_subdirectory(scenarios)
