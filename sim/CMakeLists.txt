# sim: Bullet world, robot, actuators, sensors, scenario runner, recorder, map builders and the simloc CLI.
file(GLOB SIMLOC_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cc)
add_library(simloc_sim STATIC ${SIMLOC_SIM_SOURCES})
target_include_directories(simloc_sim PUBLIC ${SIMLOC_SOURCE_DIR})
target_compile_definitions(simloc_sim PRIVATE SIMLOC_DATA_DIR="${SIMLOC_SOURCE_DIR}")
target_link_libraries(simloc_sim PUBLIC simloc_localizer simloc_render Eigen3::Eigen yaml-cpp
                      nlohmann_json::nlohmann_json PkgConfig::BULLET ${OpenCV_LIBS} OpenMP::OpenMP_CXX)

file(GLOB SIMLOC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(simloc ${SIMLOC_CLI_SOURCES})
target_link_libraries(simloc PRIVATE simloc_sim CLI11::CLI11)
# Scenario files name worlds and robots relative to the repository; the binary knows where that is.
target_compile_definitions(simloc PRIVATE SIMLOC_DATA_DIR="${SIMLOC_SOURCE_DIR}")
set_target_properties(simloc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
