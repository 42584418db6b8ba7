# localizer: maps, MCL, sensor models, active sensing, COAG, place recognition. No Bullet, OSMesa, yaml-cpp,
# nlohmann-json or sim/: it must build and run on a real robot. One target per folder (docs/architecture.md).
find_package(ZLIB REQUIRED)  # crc32 of the map files; zlib1g-dev comes with libopencv-dev

# common: messages, the Localizer interface, pose math, the input error.
simloc_module(simloc_localizer_common common PUBLIC Eigen3::Eigen)
# map: the Map interface, MLS and elevation maps, map files (PNG previews through OpenCV).
simloc_module(simloc_localizer_map map PUBLIC simloc_localizer_common OpenMP::OpenMP_CXX
              PRIVATE ${OpenCV_LIBS} ZLIB::ZLIB)
target_include_directories(simloc_localizer_map SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# The AVX-512 packet walk must round like the scalar walk: no fused multiply-adds (mls_packet_walk.h).
set_source_files_properties(map/internal/mls_packet_walk.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# filter: particles, the particle filter, motion model, resampling, weights, clustering, the model seam.
simloc_module(simloc_localizer_filter filter PUBLIC simloc_localizer_common simloc_localizer_map OpenMP::OpenMP_CXX)
# models: measurement models (the beam model).
simloc_module(simloc_localizer_models models PUBLIC simloc_localizer_filter simloc_localizer_map
              PRIVATE OpenMP::OpenMP_CXX)
# place_recognition: visual vocabulary, tf-idf index, re-ranking, relative pose, the place database file.
simloc_module(simloc_localizer_place_recognition place_recognition PUBLIC simloc_localizer_common ${OpenCV_LIBS}
              PRIVATE ZLIB::ZLIB)
target_include_directories(simloc_localizer_place_recognition SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# active: expected information gain of sensing actions over particle clusters (active MCL).
simloc_module(simloc_localizer_active active PUBLIC simloc_localizer_filter simloc_localizer_map)
# coag: COAG sweep classification (Algorithm 1) and the COAG measurement model.
simloc_module(simloc_localizer_coag coag PUBLIC simloc_localizer_filter simloc_localizer_models simloc_localizer_map)
# mcl: the localizer that wires a filter, models and a sensing policy (and its camera / Mixture-MCL variants).
simloc_module(simloc_localizer_mcl mcl PUBLIC simloc_localizer_filter simloc_localizer_models simloc_localizer_active
              simloc_localizer_coag simloc_localizer_place_recognition)
# evaluation: metrics and statistics against ground truth.
simloc_module(simloc_localizer_evaluation evaluation PUBLIC simloc_localizer_common)

# Everything of the localizer, for its tests and the simulator.
add_library(simloc_localizer INTERFACE)
target_link_libraries(simloc_localizer INTERFACE simloc_localizer_common simloc_localizer_map
                      simloc_localizer_filter simloc_localizer_models simloc_localizer_active simloc_localizer_coag simloc_localizer_place_recognition
                      simloc_localizer_mcl
                      simloc_localizer_evaluation)
