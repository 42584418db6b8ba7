# The layering check (docs/architecture.md, "Allowed dependencies"): a plain C++ program over every #include,
# run by ctest on the source tree, and its self-test on a tiny fixture tree with forbidden includes.
add_library(simloc_layering STATIC layering.cc)
target_include_directories(simloc_layering PUBLIC ${SIMLOC_SOURCE_DIR})
# GCC 12's <regex> trips a false -Wmaybe-uninitialized inside std::function under the sanitizers' -O2 build
# (GCC bug 105562 family); the warning is in the library's code, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(simloc_layering PRIVATE -Wno-maybe-uninitialized)
endif()

add_executable(layering_check layering_main.cc)
target_link_libraries(layering_check PRIVATE simloc_layering)
add_test(NAME layering COMMAND layering_check ${SIMLOC_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS layering)

add_executable(tests_layering_layering_test layering_test.cc)
target_link_libraries(tests_layering_layering_test PRIVATE simloc_layering GTest::gtest_main)
target_compile_definitions(tests_layering_layering_test PRIVATE SIMLOC_DATA_DIR="${SIMLOC_SOURCE_DIR}")
gtest_discover_tests(tests_layering_layering_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS layering)
