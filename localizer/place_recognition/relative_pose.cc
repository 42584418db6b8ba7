// Essential matrix and PnP relative pose.
#include "localizer/place_recognition/relative_pose.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

#include "localizer/common/input_error.h"

namespace simloc {
namespace {

cv::Mat CameraMatrix(const CameraIntrinsics& k) {
  return (cv::Mat_<double>(3, 3) << k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
}
cv::Mat Distortion(const CameraIntrinsics& k) { return (cv::Mat_<double>(1, 5) << k.k1, k.k2, k.p1, k.p2, k.k3); }

Eigen::Matrix3d ToEigen3(const cv::Mat& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m.at<double>(i, j);
  return r;
}

}  // namespace

void RelativePoseParams::ValidateOrThrow() const {
  if (!(ransac_threshold_px > 0)) throw InputError("", 0, "ransac_threshold_px", "must be > 0");
  if (!(confidence > 0 && confidence < 1)) throw InputError("", 0, "confidence", "must be in (0, 1)");
  if (min_essential_inliers < 5) throw InputError("", 0, "min_essential_inliers", "must be >= 5");
  if (!(pnp_reprojection_px > 0)) throw InputError("", 0, "pnp_reprojection_px", "must be > 0");
  if (pnp_iterations < 1) throw InputError("", 0, "pnp_iterations", "must be >= 1");
  if (min_pnp_inliers < 4) throw InputError("", 0, "min_pnp_inliers", "must be >= 4");
}

std::vector<cv::Point2f> NormalizedPoints(const std::vector<cv::Point2f>& px, const CameraIntrinsics& intrinsics) {
  std::vector<cv::Point2f> out;
  if (px.empty()) return out;
  cv::undistortPoints(px, out, CameraMatrix(intrinsics), Distortion(intrinsics));
  return out;
}

RelativePose EstimateRelativePose(const std::vector<cv::Point2f>& query_px, const std::vector<cv::Point2f>& db_px,
                                  const std::vector<float>& db_depth_m, const CameraIntrinsics& intrinsics,
                                  const RelativePoseParams& params) {
  params.ValidateOrThrow();
  if (query_px.size() != db_px.size() || db_depth_m.size() != db_px.size())
    throw std::invalid_argument("EstimateRelativePose: sizes differ");
  if (!(intrinsics.fx_px > 0 && intrinsics.fy_px > 0)) throw std::invalid_argument("EstimateRelativePose: no focal length");
  RelativePose out;
  const double f = 0.5 * (intrinsics.fx_px + intrinsics.fy_px);
  const std::vector<cv::Point2f> q = NormalizedPoints(query_px, intrinsics);
  const std::vector<cv::Point2f> d = NormalizedPoints(db_px, intrinsics);
  const cv::Mat identity = cv::Mat::eye(3, 3, CV_64F);

  if (static_cast<int>(q.size()) >= params.min_essential_inliers) {
    cv::Mat mask;
    const cv::Mat E = cv::findEssentialMat(d, q, identity, cv::RANSAC, params.confidence, params.ransac_threshold_px / f, mask);
    if (E.rows == 3 && E.cols == 3) {
      cv::Mat R, t;
      const int good = cv::recoverPose(E, d, q, identity, R, t, mask);
      if (good >= params.min_essential_inliers) {
        // x_query = R x_db + t: the query camera centre in the db frame is -R^T t.
        const Eigen::Matrix3d R_query_db = ToEigen3(R);
        const Eigen::Vector3d t_query_db(t.at<double>(0), t.at<double>(1), t.at<double>(2));
        out.essential_ok = true;
        out.essential_inliers = good;
        out.R_db_query = R_query_db.transpose();
        out.direction_db_query = (-(R_query_db.transpose() * t_query_db)).normalized();
      }
    }
  }

  std::vector<cv::Point3f> object;
  std::vector<cv::Point2f> image;
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (!(db_depth_m[k] > 0.0f)) continue;
    object.emplace_back(d[k].x * db_depth_m[k], d[k].y * db_depth_m[k], db_depth_m[k]);
    image.push_back(q[k]);
  }
  if (static_cast<int>(object.size()) >= params.min_pnp_inliers) {
    cv::Mat rvec, tvec, inliers;
    cv::setRNGSeed(1);  // solvePnPRansac samples with the OpenCV RNG: fixed, so a query always gives one answer
    const bool ok = cv::solvePnPRansac(object, image, identity, cv::noArray(), rvec, tvec, false, params.pnp_iterations,
                                       static_cast<float>(params.pnp_reprojection_px / f), params.confidence, inliers,
                                       cv::SOLVEPNP_EPNP);
    if (ok && inliers.rows >= params.min_pnp_inliers) {
      // Refine on the inliers.
      std::vector<cv::Point3f> in_obj;
      std::vector<cv::Point2f> in_img;
      for (int i = 0; i < inliers.rows; ++i) {
        in_obj.push_back(object[inliers.at<int>(i)]);
        in_img.push_back(image[inliers.at<int>(i)]);
      }
      cv::solvePnP(in_obj, in_img, identity, cv::noArray(), rvec, tvec, true, cv::SOLVEPNP_ITERATIVE);
      cv::Mat R;
      cv::Rodrigues(rvec, R);
      Eigen::Isometry3d T_query_db = Eigen::Isometry3d::Identity();
      T_query_db.linear() = ToEigen3(R);
      T_query_db.translation() = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
      out.pnp_ok = true;
      out.pnp_inliers = inliers.rows;
      out.T_db_query = T_query_db.inverse();
    }
  }

  if (out.essential_ok && out.pnp_ok) {
    const Eigen::Vector3d c = out.T_db_query.translation();
    if (c.norm() > 1e-9)
      out.direction_disagreement_rad = std::acos(std::clamp(c.normalized().dot(out.direction_db_query), -1.0, 1.0));
    out.rotation_disagreement_rad =
        Eigen::AngleAxisd(out.R_db_query.transpose() * out.T_db_query.linear()).angle();
  }
  return out;
}

}  // namespace simloc
