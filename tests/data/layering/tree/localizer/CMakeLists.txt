# Fixture: not built. x_high gets Eigen through x_low's PUBLIC link.
simloc_module(x_low low PUBLIC Eigen3::Eigen)
simloc_module(x_high high PRIVATE x_low)
