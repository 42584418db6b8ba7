# localizer: maps, MCL, sensor models, active sensing, COAG, place recognition. No Bullet, OSMesa or sim/.
file(GLOB SIMLOC_LOCALIZER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cc)
add_library(simloc_localizer STATIC ${SIMLOC_LOCALIZER_SOURCES})
target_include_directories(simloc_localizer PUBLIC ${SIMLOC_SOURCE_DIR})
target_link_libraries(simloc_localizer PUBLIC Eigen3::Eigen ${OpenCV_LIBS} OpenMP::OpenMP_CXX)
target_include_directories(simloc_localizer SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# zlib's crc32 checksums the map files (localizer/map_io.cc); zlib1g-dev comes with libopencv-dev.
find_package(ZLIB REQUIRED)
target_link_libraries(simloc_localizer PRIVATE ZLIB::ZLIB)
