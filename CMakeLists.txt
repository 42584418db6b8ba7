# simloc: a Bullet robot simulator and a 6-DOF Monte Carlo localizer tested against it in closed loop.
cmake_minimum_required(VERSION 3.22)
project(simloc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SIMLOC_WERROR "Treat warnings as errors" OFF)
option(SIMLOC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict positives for std::string concatenation at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(SIMLOC_WERROR)
  add_compile_options(-Werror)
endif()
if(SIMLOC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (tests/fuzz, the `fuzz` preset): clang only; every library is instrumented for coverage and
# built with ASan and UBSan, and only the fuzz targets and what they link are built (not the unit tests).
option(SIMLOC_FUZZ "Build the libFuzzer targets of tests/fuzz instead of the unit tests (clang)" OFF)
if(SIMLOC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SIMLOC_FUZZ needs clang (cmake --preset fuzz; scripts/setup --fuzz installs it)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian 12 packages only (scripts/setup installs them).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d flann calib3d)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# Boost.Math (header-only): the t and normal distributions of the sweep statistics (sim/sweep/statistics.h).
find_package(Boost 1.74 REQUIRED)
# Double-precision Bullet: exact ray hits; the define and the libraries come together from pkg-config.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# OSMesa only, never libGL (see ../shared/DESIGN.md: libGL first in the link line draws nothing).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Third-party headers are system includes so that their warnings do not drown ours.
set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES
  "$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>")

set(SIMLOC_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_compile_definitions(SIMLOC_VERSION="${PROJECT_VERSION}")

# One static library per source folder; its PUBLIC/PRIVATE links are the only edges it may use. The allowed
# edges are listed in docs/architecture.md and checked over every #include by tests/layering (ctest).
function(simloc_module target dir)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/internal/*.cc)
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${SIMLOC_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
endfunction()

add_subdirectory(localizer)
add_subdirectory(render)
add_subdirectory(sim)

enable_testing()
if(SIMLOC_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(tests)
endif()
