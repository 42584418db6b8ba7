// The relative pose (essential matrix and PnP on database depth) recovers a known synthetic motion.
#include "localizer/place_recognition/relative_pose.h"

#include <gtest/gtest.h>

#include <random>

namespace simloc {
namespace {

CameraIntrinsics Camera() {
  CameraIntrinsics k;
  k.width_px = 720;
  k.height_px = 576;
  k.fx_px = k.fy_px = 500;
  k.cx_px = 359.5;
  k.cy_px = 287.5;
  return k;
}

cv::Point2f Project(const CameraIntrinsics& k, const Eigen::Vector3d& p) {
  return {static_cast<float>(k.fx_px * p.x() / p.z() + k.cx_px), static_cast<float>(k.fy_px * p.y() / p.z() + k.cy_px)};
}

TEST(RelativePoseTest, RecoversAKnownMotion) {
  const CameraIntrinsics k = Camera();
  Eigen::Isometry3d T_db_query = Eigen::Isometry3d::Identity();
  T_db_query.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                        Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T_db_query.translation() = Eigen::Vector3d(0.6, 0.05, 0.4);
  const Eigen::Isometry3d T_query_db = T_db_query.inverse();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-3, 3), uy(-1.5, 1.5), uz(3, 8);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<cv::Point2f> q, d;
  std::vector<float> depth;
  while (q.size() < 150) {
    const Eigen::Vector3d p_db(ux(rng), uy(rng), uz(rng));
    const Eigen::Vector3d p_q = T_query_db * p_db;
    if (p_q.z() < 0.5) continue;
    cv::Point2f a = Project(k, p_q), b = Project(k, p_db);
    if (a.x < 0 || a.y < 0 || a.x > 719 || a.y > 575 || b.x < 0 || b.y < 0 || b.x > 719 || b.y > 575) continue;
    a.x += static_cast<float>(noise(rng));
    a.y += static_cast<float>(noise(rng));
    q.push_back(a);
    d.push_back(b);
    depth.push_back(static_cast<float>(p_db.z()));
  }
  for (int i = 0; i < 30; ++i) {  // outliers: wrong matches
    q.emplace_back(static_cast<float>(rng() % 720), static_cast<float>(rng() % 576));
    d.emplace_back(static_cast<float>(rng() % 720), static_cast<float>(rng() % 576));
    depth.push_back(4.0f);
  }
  const RelativePose r = EstimateRelativePose(q, d, depth, k, RelativePoseParams{});
  ASSERT_TRUE(r.pnp_ok);
  ASSERT_TRUE(r.essential_ok);
  constexpr double kPosTolM = 0.03, kRotTolRad = 0.01, kDirTolRad = 0.05;
  EXPECT_LT((r.T_db_query.translation() - T_db_query.translation()).norm(), kPosTolM);
  EXPECT_LT(Eigen::AngleAxisd(r.T_db_query.linear().transpose() * T_db_query.linear()).angle(), kRotTolRad);
  EXPECT_LT(Eigen::AngleAxisd(r.R_db_query.transpose() * T_db_query.linear()).angle(), kRotTolRad);
  EXPECT_LT(std::acos(std::clamp(r.direction_db_query.dot(T_db_query.translation().normalized()), -1.0, 1.0)), kDirTolRad);
  EXPECT_LT(r.direction_disagreement_rad, kDirTolRad);
  EXPECT_GE(r.pnp_inliers, 120);
}

TEST(RelativePoseTest, TooFewMatchesGiveNoPose) {
  const RelativePose r = EstimateRelativePose({{1, 1}, {2, 2}}, {{1, 1}, {2, 2}}, {1, 1}, Camera(), RelativePoseParams{});
  EXPECT_FALSE(r.pnp_ok);
  EXPECT_FALSE(r.essential_ok);
}

TEST(RelativePoseTest, SizesMustAgree) {
  EXPECT_THROW(EstimateRelativePose({{1, 1}}, {}, {}, Camera(), RelativePoseParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace simloc
