# Fixture: not built. x_top's row allows yaml-cpp, which it does not link (# comments are ignored: yaml-cpp).
simloc_module(x_top top PUBLIC x_high
              PRIVATE x_low Eigen3::Eigen)
simloc_module(x_orphan orphan)
