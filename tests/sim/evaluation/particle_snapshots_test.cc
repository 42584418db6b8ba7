// Particle snapshots: every position while within the budget, an evenly strided subsample after it.
#include "sim/evaluation/particle_snapshots.h"

#include <gtest/gtest.h>

namespace simloc::sim {
namespace {

ParticleSet Line(std::size_t n) {
  ParticleSet s;
  s.Resize(n);
  for (std::size_t i = 0; i < n; ++i) s.x_m[i] = static_cast<double>(i);
  return s;
}

TEST(ParticleSnapshotsTest, FullWithinTheBudgetThenSubsampled) {
  SnapshotParams p;
  p.budget_points = 250;
  p.subsampled_particles = 10;
  ParticleSnapshots snapshots(p);
  UpdateDiagnostics d;
  d.update_index = 1;
  d.stamp_s = 0.5;
  d.resampled = true;
  snapshots.Add(d, Line(100));  // 100 of 250
  snapshots.Add(d, Line(100));  // 200 of 250
  EXPECT_FALSE(snapshots.any_subsampled());
  snapshots.Add(d, Line(100));  // would exceed: every 10th particle
  ASSERT_EQ(snapshots.snapshots().size(), 3u);
  const ParticleSnapshot& last = snapshots.snapshots().back();
  EXPECT_TRUE(last.subsampled);
  ASSERT_EQ(last.positions_m.size(), 10u);
  EXPECT_FLOAT_EQ(last.positions_m[1].x(), 10.0f);
  EXPECT_EQ(last.update_index, 1);
  EXPECT_DOUBLE_EQ(last.stamp_s, 0.5);
  EXPECT_TRUE(last.resampled);
  EXPECT_EQ(snapshots.snapshots().front().positions_m.size(), 100u);
  EXPECT_TRUE(snapshots.any_subsampled());
  EXPECT_EQ(snapshots.stored_points(), 210u);
}

TEST(ParticleSnapshotsTest, SmallSetsAreNeverSubsampled) {
  SnapshotParams p;
  p.budget_points = 5;
  p.subsampled_particles = 10;
  ParticleSnapshots snapshots(p);
  snapshots.Add(UpdateDiagnostics{}, Line(8));  // over the budget, but not more than subsampled_particles
  EXPECT_FALSE(snapshots.any_subsampled());
  EXPECT_EQ(snapshots.snapshots().front().positions_m.size(), 8u);
}

}  // namespace
}  // namespace simloc::sim
