# sim: Bullet world, robot, actuators, sensors, scenario runner, recorder, map builders and the simloc CLI.
# One target per folder, each linking only what it may use (docs/architecture.md, checked by tests/layering).

# common: strict YAML reading, data paths (and the shared file helpers).
simloc_module(simloc_sim_common common PUBLIC simloc_localizer_common Eigen3::Eigen yaml-cpp)
target_compile_definitions(simloc_sim_common PRIVATE SIMLOC_DATA_DIR="${SIMLOC_SOURCE_DIR}")
# world: the one plain world description, its loader and the exact ray caster.
simloc_module(simloc_sim_world world PUBLIC simloc_sim_common PRIVATE ${OpenCV_LIBS})
# robot: the robot description and its loader.
simloc_module(simloc_sim_robot robot PUBLIC simloc_sim_common)
# physics: Bullet (only here).
simloc_module(simloc_sim_physics physics PUBLIC simloc_sim_world simloc_sim_robot PRIVATE PkgConfig::BULLET)
# scene: world description -> render meshes.
simloc_module(simloc_sim_scene scene PUBLIC simloc_sim_world simloc_render)
# sensors: laser, pan/tilt unit, IMU, odometry, camera.
simloc_module(simloc_sim_sensors sensors PUBLIC simloc_sim_world simloc_sim_robot simloc_sim_scene
              simloc_localizer_common PRIVATE ${OpenCV_LIBS} OpenMP::OpenMP_CXX)
# control: route following controllers.
simloc_module(simloc_sim_control control PUBLIC simloc_sim_robot)
# mapping: map builders and the one map cache.
simloc_module(simloc_sim_mapping mapping PUBLIC simloc_sim_world simloc_localizer_map PRIVATE OpenMP::OpenMP_CXX)
# scenario: scenario files, the closed-loop runner, the localizer section.
simloc_module(simloc_sim_scenario scenario PUBLIC simloc_sim_world simloc_sim_robot simloc_sim_control
              simloc_sim_sensors simloc_sim_physics simloc_localizer_mcl)
# recording: run folders, datasets (no JSON library: callers serialise, the recorder writes text).
simloc_module(simloc_sim_recording recording PUBLIC simloc_sim_scenario PRIVATE ${OpenCV_LIBS})
# evaluation: closed-loop evaluation (localizer factory, map, snapshots, metrics files, plots, expectations).
simloc_module(simloc_sim_evaluation evaluation PUBLIC simloc_sim_scenario simloc_sim_recording
              simloc_sim_mapping simloc_localizer PRIVATE nlohmann_json::nlohmann_json ${OpenCV_LIBS})
# bench: benchmark engines (physics, closed-loop simulation, MCL update, map ray casting, map agreement,
# rendering); options, printing and JSON stay in cli/.
simloc_module(simloc_sim_bench bench PUBLIC simloc_sim_physics simloc_sim_world simloc_sim_scenario
              simloc_localizer_map simloc_localizer_filter simloc_localizer_models simloc_localizer_active
              PRIVATE simloc_sim_scene simloc_sim_sensors OpenMP::OpenMP_CXX)
# coag: COAG Table I (feature errors against a reference map at random poses), its Fig. 9 picture and the
# COAG benchmark engine.
simloc_module(simloc_sim_coag coag PUBLIC simloc_sim_world simloc_sim_robot simloc_localizer_coag
              simloc_localizer_map PRIVATE simloc_sim_sensors simloc_sim_bench simloc_localizer_mcl
              ${OpenCV_LIBS} OpenMP::OpenMP_CXX)
target_include_directories(simloc_sim_coag SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# sweep: many seeds and configurations as `simloc run` processes, statistics (Boost.Math), reports, Slurm scripts.
simloc_module(simloc_sim_sweep sweep PUBLIC simloc_sim_common PRIVATE nlohmann_json::nlohmann_json Boost::headers)

add_library(simloc_sim INTERFACE)
target_link_libraries(simloc_sim INTERFACE simloc_sim_common simloc_sim_world simloc_sim_robot
                      simloc_sim_physics simloc_sim_scene simloc_sim_sensors simloc_sim_control
                      simloc_sim_mapping simloc_sim_scenario simloc_sim_recording simloc_sim_evaluation
                      simloc_sim_bench simloc_sim_coag simloc_sim_sweep)

file(GLOB SIMLOC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(simloc ${SIMLOC_CLI_SOURCES})
target_link_libraries(simloc PRIVATE simloc_sim CLI11::CLI11 ${OpenCV_LIBS} OpenMP::OpenMP_CXX)
# Scenario files name worlds and robots relative to the repository; the binary knows where that is.
target_compile_definitions(simloc PRIVATE SIMLOC_DATA_DIR="${SIMLOC_SOURCE_DIR}")
set_target_properties(simloc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
