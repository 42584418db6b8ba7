// The place database: building from synthetic images, querying, and the file (round trip and bad files).
#include "localizer/place_recognition/place_database.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <random>

#include "localizer/common/input_error.h"
#include "localizer/place_recognition/place_recognizer.h"
#include "tests/test_support/temp_dir.h"

namespace simloc {
namespace {

constexpr int kW = 320, kH = 240;

// A picture of random shapes, different for every seed, with a constant depth of 3 m.
Image Picture(int seed) {
  cv::Mat rgb(kH, kW, CV_8UC3, cv::Scalar(128, 128, 128));
  std::mt19937 rng(seed);
  for (int i = 0; i < 40; ++i) {
    const cv::Point c(static_cast<int>(rng() % kW), static_cast<int>(rng() % kH));
    const cv::Scalar col(rng() % 256, rng() % 256, rng() % 256);
    if (i % 2) cv::circle(rgb, c, 5 + static_cast<int>(rng() % 20), col, -1);
    else cv::rectangle(rgb, c, c + cv::Point(8 + static_cast<int>(rng() % 30), 8 + static_cast<int>(rng() % 30)), col, -1);
  }
  Image im;
  im.intrinsics.width_px = kW;
  im.intrinsics.height_px = kH;
  im.intrinsics.fx_px = im.intrinsics.fy_px = 250;
  im.intrinsics.cx_px = (kW - 1) / 2.0;
  im.intrinsics.cy_px = (kH - 1) / 2.0;
  im.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  im.depth_m.assign(static_cast<std::size_t>(kW) * kH, 3.0f);
  return im;
}

PlaceDatabase Build(FeatureType type) {
  PlaceDatabaseParams p;
  p.features.type = type;
  p.features.max_features = 300;
  p.vocabulary.words = 64;
  p.vocabulary.max_train_descriptors = 5000;
  PlaceDatabaseBuilder b(p);
  for (int i = 0; i < 6; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(i, 0, 1);
    b.Add(Picture(i), T);
  }
  return b.Finish();
}

class PlaceDatabaseTest : public ::testing::TestWithParam<FeatureType> {};

TEST_P(PlaceDatabaseTest, AnImageOfTheDatabaseRetrievesItselfWithBothScores) {
  const PlaceDatabase db = Build(GetParam());
  ASSERT_EQ(db.images.size(), 6u);
  for (SimilarityScore s : {SimilarityScore::kInnerProduct, SimilarityScore::kMinFrequency}) {
    for (bool rerank : {false, true}) {
      PlaceQueryParams q;
      q.score = s;
      q.rerank = rerank;
      q.shortlist = 5;
      const PlaceQueryResult r = QueryPlace(db, Picture(4), q);
      ASSERT_FALSE(r.top.empty());
      EXPECT_EQ(r.top[0].image, 4) << SimilarityScoreName(s) << " rerank " << rerank;
      EXPECT_LE(r.top.size(), 3u);
      // Same image, flat scene at 3 m: PnP finds the database camera itself.
      ASSERT_EQ(r.top[0].source, PoseSource::kPnp);
      EXPECT_LT((r.top[0].T_world_camera.translation() - Eigen::Vector3d(4, 0, 1)).norm(), 0.05);
    }
  }
}

TEST_P(PlaceDatabaseTest, FileRoundTripKeepsEverything) {
  const PlaceDatabase db = Build(GetParam());
  test_support::ScopedTempDir dir;
  const auto path = dir / "db.simplace";
  SavePlaceDatabase(db, path);
  const PlaceDatabase back = LoadPlaceDatabase(path);
  ASSERT_EQ(back.images.size(), db.images.size());
  EXPECT_EQ(back.params.features.type, GetParam());
  EXPECT_EQ(cv::norm(back.vocabulary->centers(), db.vocabulary->centers(), cv::NORM_INF), 0.0);
  for (std::size_t j = 0; j < db.images.size(); ++j) {
    EXPECT_EQ(back.images[j].words, db.images[j].words);
    EXPECT_EQ(back.images[j].depth_m, db.images[j].depth_m);
    EXPECT_TRUE(back.images[j].T_world_camera.isApprox(db.images[j].T_world_camera));
    EXPECT_EQ(cv::norm(back.images[j].descriptors, db.images[j].descriptors, cv::NORM_INF), 0.0);
  }
  const PlaceQueryResult a = QueryPlace(db, Picture(2), PlaceQueryParams{});
  const PlaceQueryResult b = QueryPlace(back, Picture(2), PlaceQueryParams{});
  ASSERT_EQ(a.top.size(), b.top.size());
  for (std::size_t i = 0; i < a.top.size(); ++i) {
    EXPECT_EQ(a.top[i].image, b.top[i].image);
    EXPECT_DOUBLE_EQ(a.top[i].score, b.top[i].score);
  }
}

TEST_P(PlaceDatabaseTest, AHalfScaleEqualizedDatabaseRetrievesAndKeepsItsParamsInTheFile) {
  PlaceDatabaseParams p;
  p.features.type = GetParam();
  p.features.max_features = 300;
  p.features.image_scale = 0.5;
  p.features.equalize = true;
  p.vocabulary.words = 64;
  p.vocabulary.max_train_descriptors = 5000;
  PlaceDatabaseBuilder b(p);
  for (int i = 0; i < 6; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(i, 0, 1);
    b.Add(Picture(i), T);
  }
  const PlaceDatabase db = b.Finish();
  // Keypoints are in full-resolution pixels: some lie beyond the half-size image.
  float max_x = 0;
  for (const PlaceImage& im : db.images)
    for (const cv::KeyPoint& k : im.keypoints) {
      EXPECT_GE(k.pt.x, -0.5f);
      EXPECT_LT(k.pt.x, kW - 0.5f);
      EXPECT_LT(k.pt.y, kH - 0.5f);
      max_x = std::max(max_x, k.pt.x);
    }
  EXPECT_GT(max_x, kW / 2.0f + 20.0f);
  const PlaceQueryResult r = QueryPlace(db, Picture(3), PlaceQueryParams{});
  ASSERT_FALSE(r.top.empty());
  EXPECT_EQ(r.top[0].image, 3);
  ASSERT_EQ(r.top[0].source, PoseSource::kPnp);
  EXPECT_LT((r.top[0].T_world_camera.translation() - Eigen::Vector3d(3, 0, 1)).norm(), 0.05);
  test_support::ScopedTempDir dir;
  SavePlaceDatabase(db, dir / "db.simplace");
  const PlaceDatabase back = LoadPlaceDatabase(dir / "db.simplace");
  EXPECT_EQ(back.params.features.image_scale, 0.5);
  EXPECT_TRUE(back.params.features.equalize);
  FeatureParams bad;
  bad.image_scale = 0.05;
  EXPECT_THROW(bad.ValidateOrThrow(), InputError);
}

INSTANTIATE_TEST_SUITE_P(Features, PlaceDatabaseTest, ::testing::Values(FeatureType::kSift, FeatureType::kOrb),
                         [](const auto& info) { return std::string(FeatureTypeName(info.param)); });

std::string ReadAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void WriteAll(const std::filesystem::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

void ExpectBadFile(const std::filesystem::path& p, const std::string& reason_part) {
  try {
    LoadPlaceDatabase(p, "--db");
    FAIL() << "no error for " << reason_part;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), p.string());
    EXPECT_EQ(e.key(), "--db");
    EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.reason();
  }
}

TEST(PlaceDatabaseFileTest, BadFilesAreInputErrors) {
  const PlaceDatabase db = Build(FeatureType::kOrb);
  test_support::ScopedTempDir dir;
  const auto good = dir / "good.simplace";
  SavePlaceDatabase(db, good);
  const std::string bytes = ReadAll(good);

  ExpectBadFile(dir / "missing.simplace", "cannot open");
  WriteAll(dir / "short", bytes.substr(0, 10));
  ExpectBadFile(dir / "short", "too short");
  std::string magic = bytes;
  magic[0] = 'X';
  WriteAll(dir / "magic", magic);
  ExpectBadFile(dir / "magic", "bad magic");
  std::string version = bytes;
  version[8] = 9;
  WriteAll(dir / "version", version);
  ExpectBadFile(dir / "version", "unsupported place database version 9");
  WriteAll(dir / "truncated", bytes.substr(0, bytes.size() - 7));
  ExpectBadFile(dir / "truncated", "truncated");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x5a;
  WriteAll(dir / "flipped", flipped);
  ExpectBadFile(dir / "flipped", "checksum");
}

TEST(PlaceDatabaseFileTest, SaveIntoAMissingFolderIsAnInputError) {
  const PlaceDatabase db = Build(FeatureType::kOrb);
  test_support::ScopedTempDir dir;
  EXPECT_THROW(SavePlaceDatabase(db, dir / "no" / "such" / "db.simplace", "--out"), InputError);
}

}  // namespace
}  // namespace simloc
