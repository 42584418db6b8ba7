# Unit tests: one executable per tests/<layer>/<folder>/<concept>_test.cc, mirroring the source tree, so each
# concept builds and runs on its own. Closed-loop scenario tests live in tests/scenarios, the layering check in
# tests/layering.
include(GoogleTest)

function(simloc_add_unit_tests layer)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cc)
  foreach(source ${sources})
    file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${source})
    string(REGEX REPLACE "\\.cc$" "" rel ${rel})
    string(REPLACE "/" "_" target ${rel})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
    target_compile_definitions(${target} PRIVATE SIMLOC_DATA_DIR="${SIMLOC_SOURCE_DIR}"
                               SIMLOC_BINARY="$<TARGET_FILE:simloc>")
    # Sim tests run the real `simloc` binary (SIMLOC_BINARY): it is built before them, and a test whose
    # binary is missing fails instead of skipping.
    if(layer STREQUAL "sim")
      add_dependencies(${target} simloc)
    endif()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endforeach()
endfunction()

simloc_add_unit_tests(localizer simloc_localizer ${OpenCV_LIBS})
simloc_add_unit_tests(render simloc_render)
simloc_add_unit_tests(sim simloc_sim ${OpenCV_LIBS})
add_subdirectory(scenarios)
add_subdirectory(layering)
# The physics test checks the Bullet terrain shape itself and the ray caster test checks the exact caster
# against Bullet, so these two (alone beside sim/physics/) see Bullet.
target_link_libraries(sim_physics_physics_world_test PRIVATE PkgConfig::BULLET)
target_link_libraries(sim_world_world_raycaster_test PRIVATE PkgConfig::BULLET)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim/sweep/sweep.cmake)
