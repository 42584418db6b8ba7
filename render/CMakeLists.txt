# render: OSMesa off-screen rendering of generic meshes. Knows nothing of worlds, Bullet or sim/.
file(GLOB SIMLOC_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cc)
add_library(simloc_render STATIC ${SIMLOC_RENDER_SOURCES})
target_include_directories(simloc_render PUBLIC ${SIMLOC_SOURCE_DIR})
target_link_libraries(simloc_render PUBLIC Eigen3::Eigen PRIVATE PkgConfig::OSMESA)
