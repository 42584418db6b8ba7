// Ratio-test matching and the orientation histogram check.
#include "localizer/place_recognition/geometric_check.h"

#include <cmath>
#include <numbers>
#include <opencv2/features2d.hpp>
#include <stdexcept>

#include "localizer/common/input_error.h"

namespace simloc {
namespace {

double Wrap360(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d < 0) d += 360.0;
  return d;
}
double WrapPm180(double deg) {
  const double d = Wrap360(deg);
  return d >= 180.0 ? d - 360.0 : d;
}

}  // namespace

void MatchParams::ValidateOrThrow() const {
  if (!(ratio > 0.0 && ratio <= 1.0)) throw InputError("", 0, "ratio", "must be in (0, 1]");
}

void OrientationCheckParams::ValidateOrThrow() const {
  if (bins < 4 || bins > 720) throw InputError("", 0, "bins", "must be in [4, 720]");
  if (!(tolerance_deg > 0.0 && tolerance_deg <= 180.0)) throw InputError("", 0, "tolerance_deg", "must be in (0, 180]");
}

std::vector<cv::DMatch> MatchDescriptors(const cv::Mat& query, const cv::Mat& database, FeatureType type,
                                         const MatchParams& params) {
  params.ValidateOrThrow();
  std::vector<cv::DMatch> out;
  if (query.rows == 0 || database.rows < 2) return out;
  if (query.type() != database.type() || query.cols != database.cols)
    throw std::invalid_argument("MatchDescriptors: descriptor types differ");
  cv::BFMatcher matcher(type == FeatureType::kSift ? cv::NORM_L2 : cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(query, database, knn, 2);
  for (const std::vector<cv::DMatch>& m : knn)
    if (m.size() == 2 && m[0].distance < params.ratio * m[1].distance) out.push_back(m[0]);
  return out;
}

OrientationCheck CheckOrientations(const std::vector<cv::KeyPoint>& query, const std::vector<cv::KeyPoint>& database,
                                   const std::vector<cv::DMatch>& matches, const OrientationCheckParams& params) {
  params.ValidateOrThrow();
  OrientationCheck out;
  if (matches.empty()) return out;
  const double bin_deg = 360.0 / params.bins;
  std::vector<double> diff(matches.size());
  std::vector<int> hist(params.bins, 0);
  for (std::size_t k = 0; k < matches.size(); ++k) {
    const cv::DMatch& m = matches[k];
    if (m.queryIdx < 0 || m.queryIdx >= static_cast<int>(query.size()) || m.trainIdx < 0 ||
        m.trainIdx >= static_cast<int>(database.size()))
      throw std::invalid_argument("CheckOrientations: match index out of range");
    diff[k] = Wrap360(query[m.queryIdx].angle - database[m.trainIdx].angle);
    ++hist[std::min(params.bins - 1, static_cast<int>(diff[k] / bin_deg))];
  }
  int peak = 0;
  for (int b = 1; b < params.bins; ++b)
    if (hist[b] > hist[peak]) peak = b;
  // Circular mean of the peak bin's differences.
  double s = 0, c = 0;
  for (std::size_t k = 0; k < matches.size(); ++k) {
    if (std::min(params.bins - 1, static_cast<int>(diff[k] / bin_deg)) != peak) continue;
    s += std::sin(diff[k] * std::numbers::pi / 180.0);
    c += std::cos(diff[k] * std::numbers::pi / 180.0);
  }
  out.dominant_rotation_deg = Wrap360(std::atan2(s, c) * 180.0 / std::numbers::pi);
  for (std::size_t k = 0; k < matches.size(); ++k)
    if (std::abs(WrapPm180(diff[k] - out.dominant_rotation_deg)) <= params.tolerance_deg) out.inliers.push_back(matches[k]);
  return out;
}

}  // namespace simloc
