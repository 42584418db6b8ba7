# render: OSMesa off-screen rendering of generic meshes. Knows nothing of worlds, Bullet or sim/.
simloc_module(simloc_render . PUBLIC Eigen3::Eigen PRIVATE PkgConfig::OSMESA)
