# Unit tests per module (tests/<module>/*_test.cc) and closed-loop scenario tests (tests/scenarios).
include(GoogleTest)

function(simloc_add_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE SIMLOC_DATA_DIR="${SIMLOC_SOURCE_DIR}"
                             SIMLOC_BINARY="$<TARGET_FILE:simloc>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

simloc_add_test_suite(localizer_tests localizer simloc_localizer)
simloc_add_test_suite(render_tests render simloc_render)
simloc_add_test_suite(sim_tests sim simloc_sim)
add_subdirectory(scenarios)
