// The localizer factory: "mcl" gives a working MCL localizer with the spec's params and the observer seam;
// an unknown algorithm, a bad param and a missing map are refused.
#include "localizer/mcl/localizer_factory.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc {
namespace {

using testing::BoxWorldMap;

LocalizerSpec TrackingSpec(int particles) {
  LocalizerSpec spec;
  spec.mcl.filter.num_particles = particles;
  spec.mcl.filter.terrain.use_imu_attitude = false;
  spec.mcl.beam.max_beams = 20;
  spec.mcl.T_world_base_init = MakePose(3, 2, 0, 0, 0, 0);
  return spec;
}

TEST(LocalizerFactoryTest, MclIsKnownAndBuildsAnMclLocalizerWithTheSpecsParams) {
  EXPECT_EQ(KnownLocalizerAlgorithms(), (std::vector<std::string>{"mcl", "coag", "active_mcl", "c2f", "mixture"}));
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  std::unique_ptr<Localizer> localizer = MakeLocalizer(TrackingSpec(123), map);
  ASSERT_NE(localizer, nullptr);
  EXPECT_NE(dynamic_cast<MclLocalizer*>(localizer.get()), nullptr);

  // The observer is set through the Localizer interface and sees the spec's particle count.
  int observed = 0;
  std::size_t observed_particles = 0;
  localizer->SetUpdateObserver([&](const UpdateDiagnostics& d, const ParticleSet& particles, const PoseEstimate&) {
    ++observed;
    observed_particles = particles.size();
    EXPECT_EQ(d.num_particles, 123);
  });
  Odometry odometry;
  localizer->OnOdometry(odometry);
  const Eigen::Isometry3d T_base_laser = MakePose(0.17, 0, 0.49, 0, 0, 0);
  localizer->OnLaserScan(testing::SimulateScan(*map, MakePose(3, 2, 0, 0, 0, 0), T_base_laser));
  EXPECT_EQ(observed, 1);  // the first scan always updates
  EXPECT_EQ(observed_particles, 123u);
  EXPECT_EQ(localizer->TakeDiagnostics().size(), 1u);
}

TEST(LocalizerFactoryTest, UnknownAlgorithmIsBadInputNamingTheKnownOnes) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  LocalizerSpec spec = TrackingSpec(50);
  spec.algorithm = "active";
  try {
    MakeLocalizer(spec, map);
    FAIL() << "an unknown algorithm must throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "algorithm");
    EXPECT_NE(e.reason().find("'active'"), std::string::npos) << e.reason();
    EXPECT_NE(e.reason().find("known: mcl, coag"), std::string::npos) << e.reason();
  }
}

TEST(LocalizerFactoryTest, BadParamsAndAMissingMapAreRefused) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  LocalizerSpec spec = TrackingSpec(50);
  spec.mcl.max_scans_per_update = 0;
  EXPECT_THROW(MakeLocalizer(spec, map), InputError);
  EXPECT_THROW(MakeLocalizer(TrackingSpec(50), nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace simloc
