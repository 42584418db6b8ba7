// Texture generator: deterministic, seed-dependent, tileable surfaces and busy posters.
#include "render/texture_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace simloc::render {
namespace {

constexpr TextureKind kAllKinds[] = {TextureKind::kBrick,  TextureKind::kConcrete, TextureKind::kBark,
                                     TextureKind::kFoliage, TextureKind::kGrass,   TextureKind::kAsphalt,
                                     TextureKind::kWood,   TextureKind::kCarpet,   TextureKind::kPaintedWall,
                                     TextureKind::kMetal,  TextureKind::kTile,     TextureKind::kPoster,
                                     TextureKind::kCarpetTiles};

double MeanAbsColumnStep(const TextureImage& t, int c0, int c1) {
  double sum = 0;
  for (int r = 0; r < t.height_px; ++r) {
    for (int k = 0; k < 3; ++k) {
      sum += std::abs(t.rgb[(r * t.width_px + c0) * 3 + k] - t.rgb[(r * t.width_px + c1) * 3 + k]);
    }
  }
  return sum / (t.height_px * 3);
}

TEST(TextureGeneratorTest, SameSeedSameBytesDifferentSeedDifferentBytes) {
  for (TextureKind kind : kAllKinds) {
    const TextureImage a = GenerateTexture(kind, 7, 64);
    const TextureImage b = GenerateTexture(kind, 7, 64);
    const TextureImage c = GenerateTexture(kind, 8, 64);
    ASSERT_EQ(a.width_px, 64);
    ASSERT_EQ(a.rgb.size(), 64u * 64u * 3u);
    EXPECT_EQ(a.rgb, b.rgb) << static_cast<int>(kind);
    EXPECT_NE(a.rgb, c.rgb) << static_cast<int>(kind);
  }
}

TEST(TextureGeneratorTest, SurfacesHaveDetailAndTileSeamlessly) {
  for (TextureKind kind : kAllKinds) {
    if (kind == TextureKind::kPoster) continue;
    const TextureImage t = GenerateTexture(kind, 3, 128);
    // Not flat.
    double mean = 0, var = 0;
    for (uint8_t v : t.rgb) mean += v;
    mean /= t.rgb.size();
    for (uint8_t v : t.rgb) var += (v - mean) * (v - mean);
    EXPECT_GT(std::sqrt(var / t.rgb.size()), 1.0) << static_cast<int>(kind);
    // The wrap-around step (last column to first) is no larger than a typical neighbour step, with margin.
    double inner = 0;
    for (int c = 0; c + 1 < 128; ++c) inner += MeanAbsColumnStep(t, c, c + 1);
    inner /= 127;
    EXPECT_LT(MeanAbsColumnStep(t, 127, 0), 3.0 * inner + 4.0) << static_cast<int>(kind);
  }
}

TEST(TextureGeneratorTest, PostersAreBusyAndDistinct) {
  const TextureImage a = GenerateTexture(TextureKind::kPoster, 1, 256);
  const TextureImage b = GenerateTexture(TextureKind::kPoster, 2, 256);
  // Strong edges: many neighbouring pixel pairs differ a lot.
  auto strong_edges = [](const TextureImage& t) {
    int n = 0;
    for (int r = 0; r < t.height_px; ++r) {
      for (int c = 0; c + 1 < t.width_px; ++c) {
        int d = 0;
        for (int k = 0; k < 3; ++k) d += std::abs(t.rgb[(r * t.width_px + c) * 3 + k] - t.rgb[(r * t.width_px + c + 1) * 3 + k]);
        n += d > 60;
      }
    }
    return n;
  };
  EXPECT_GT(strong_edges(a), 1000);
  EXPECT_GT(strong_edges(b), 1000);
  int differing = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) differing += std::abs(a.rgb[i] - b.rgb[i]) > 40;
  EXPECT_GT(differing, 256 * 256 / 4);
}

// The office fittings (radiator, wall plates, notice board) are pictures: deterministic, and different seeds
// give different pictures; each has strong edges (channels, holes, pinned sheets) for a camera to find.
TEST(TextureGeneratorTest, FittingPicturesAreDeterministicAndHaveEdges) {
  for (TextureKind kind : {TextureKind::kRadiator, TextureKind::kWallPlate, TextureKind::kNoticeBoard}) {
    const TextureImage a = GenerateTexture(kind, 1, 256);
    EXPECT_EQ(a.rgb, GenerateTexture(kind, 1, 256).rgb) << static_cast<int>(kind);
    EXPECT_NE(a.rgb, GenerateTexture(kind, 2, 256).rgb) << static_cast<int>(kind);
    int strong = 0;
    for (int r = 0; r < a.height_px; ++r) {
      for (int c = 0; c + 1 < a.width_px; ++c) {
        int d = 0;
        for (int k = 0; k < 3; ++k) d += std::abs(a.rgb[(r * a.width_px + c) * 3 + k] - a.rgb[(r * a.width_px + c + 1) * 3 + k]);
        strong += d > 60;
      }
    }
    EXPECT_GT(strong, 200) << static_cast<int>(kind);
  }
  // Wall plates: seed % 4 picks the plate, so seeds 0 and 4 are the same kind of plate (a double socket).
  EXPECT_EQ(GenerateTexture(TextureKind::kWallPlate, 0, 64).rgb, GenerateTexture(TextureKind::kWallPlate, 4, 64).rgb);
}

// Carpet tiles: the seams show as dark lines at the texture's edges and middle (where four tiles meet).
TEST(TextureGeneratorTest, CarpetTilesHaveSeams) {
  const TextureImage t = GenerateTexture(TextureKind::kCarpetTiles, 0, 128);
  auto row_mean = [&](int r) {
    double sum = 0;
    for (int c = 0; c < t.width_px; ++c) sum += t.rgb[(r * t.width_px + c) * 3 + 1];
    return sum / t.width_px;
  };
  EXPECT_LT(row_mean(0), 0.8 * row_mean(32));
  EXPECT_LT(row_mean(64), 0.8 * row_mean(32));
}

TEST(TextureGeneratorTest, RejectsSillySizes) {
  EXPECT_THROW(GenerateTexture(TextureKind::kBrick, 0, 2), std::invalid_argument);
  EXPECT_THROW(GenerateTexture(TextureKind::kBrick, 0, 100000), std::invalid_argument);
}

TEST(TextureGeneratorTest, MeanLinearColorDecodesSrgb) {
  TextureImage t;
  t.width_px = t.height_px = 1;
  t.rgb = {255, 188, 0};
  const Eigen::Vector3f m = MeanLinearColor(t);
  EXPECT_NEAR(m.x(), 1.0f, 1e-4);
  EXPECT_NEAR(m.y(), 0.5f, 0.01f);
  EXPECT_NEAR(m.z(), 0.0f, 1e-6);
}

}  // namespace
}  // namespace simloc::render
