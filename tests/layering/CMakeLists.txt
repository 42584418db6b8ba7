# The layering check (docs/architecture.md, "Allowed dependencies"): a plain C++ program over every #include,
# run by ctest on the source tree, and its self-test on a tiny fixture tree with forbidden includes.
add_library(simloc_layering STATIC layering.cc)
target_include_directories(simloc_layering PUBLIC ${SIMLOC_SOURCE_DIR})

add_executable(layering_check layering_main.cc)
target_link_libraries(layering_check PRIVATE simloc_layering)
add_test(NAME layering COMMAND layering_check ${SIMLOC_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS layering)

add_executable(tests_layering_layering_test layering_test.cc)
target_link_libraries(tests_layering_layering_test PRIVATE simloc_layering GTest::gtest_main)
target_compile_definitions(tests_layering_layering_test PRIVATE SIMLOC_DATA_DIR="${SIMLOC_SOURCE_DIR}")
gtest_discover_tests(tests_layering_layering_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS layering)
