// The orientation histogram keeps the matches that agree with the dominant rotation and removes the others.
#include "localizer/place_recognition/geometric_check.h"

#include <gtest/gtest.h>

#include <set>

#include "localizer/common/input_error.h"

namespace simloc {
namespace {

struct Fixture {
  std::vector<cv::KeyPoint> query, db;
  std::vector<cv::DMatch> matches;
  void Add(float db_angle, float rotation_deg) {
    cv::KeyPoint a, b;
    b.angle = db_angle;
    a.angle = std::fmod(db_angle + rotation_deg + 720.0f, 360.0f);
    db.push_back(b);
    query.push_back(a);
    matches.emplace_back(static_cast<int>(query.size()) - 1, static_cast<int>(db.size()) - 1, 0.0f);
  }
};

TEST(GeometricCheckTest, KeepsTheDominantRotationAndRemovesTheRest) {
  Fixture f;
  for (int i = 0; i < 20; ++i) f.Add(10.0f * i, 30.0f + static_cast<float>(i % 5) - 2.0f);  // 28..32 deg
  const std::vector<float> outliers = {100, 170, 200, 260, 300, -60};
  for (std::size_t i = 0; i < outliers.size(); ++i) f.Add(5.0f * i, outliers[i]);
  const OrientationCheck c = CheckOrientations(f.query, f.db, f.matches, OrientationCheckParams{});
  EXPECT_NEAR(c.dominant_rotation_deg, 30.0, 2.0);
  ASSERT_EQ(c.inliers.size(), 20u);
  for (const cv::DMatch& m : c.inliers) EXPECT_LT(m.queryIdx, 20);
}

TEST(GeometricCheckTest, WrapsAroundZero) {
  Fixture f;
  for (int i = 0; i < 10; ++i) f.Add(20.0f * i, i % 2 == 0 ? -3.0f : 3.0f);  // 357 and 3 deg
  f.Add(0.0f, 180.0f);
  const OrientationCheck c = CheckOrientations(f.query, f.db, f.matches, OrientationCheckParams{});
  EXPECT_EQ(c.inliers.size(), 10u);
}

TEST(GeometricCheckTest, NoMatchesNoInliers) {
  EXPECT_TRUE(CheckOrientations({}, {}, {}, OrientationCheckParams{}).inliers.empty());
}

TEST(GeometricCheckTest, BadParams) {
  OrientationCheckParams p;
  p.bins = 1;
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  MatchParams m;
  m.ratio = 1.5;
  EXPECT_THROW(m.ValidateOrThrow(), InputError);
}

TEST(GeometricCheckTest, RatioTestMatchesDistinctDescriptors) {
  cv::Mat db(3, 32, CV_8U, cv::Scalar(0));
  db.row(1).setTo(cv::Scalar(0xFF));
  db.row(2).colRange(0, 16).setTo(cv::Scalar(0xFF));
  cv::Mat q = db.row(1).clone();
  const std::vector<cv::DMatch> m = MatchDescriptors(q, db, FeatureType::kOrb, MatchParams{});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].trainIdx, 1);
}

}  // namespace
}  // namespace simloc
