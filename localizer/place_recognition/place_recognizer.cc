// The place recognition pipeline.
#include "localizer/place_recognition/place_recognizer.h"

#include <algorithm>
#include <chrono>

#include "localizer/common/input_error.h"

namespace simloc {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

void PlaceQueryParams::ValidateOrThrow() const {
  if (top < 1 || top > 100) throw InputError("", 0, "top", "must be in [1, 100]");
  if (shortlist < top) throw InputError("", 0, "shortlist", "must be >= top");
  match.ValidateOrThrow();
  orientation.ValidateOrThrow();
  pose.ValidateOrThrow();
}

const char* PoseSourceName(PoseSource source) {
  switch (source) {
    case PoseSource::kPnp: return "pnp";
    case PoseSource::kEssential: return "essential";
    default: return "none";
  }
}

PlaceQueryResult QueryPlace(const PlaceDatabase& db, const Image& image, const PlaceQueryParams& params) {
  return QueryPlace(db, GreyFromImage(image), image.T_base_camera, params);
}

PlaceQueryResult QueryPlace(const PlaceDatabase& db, const cv::Mat& grey, const Eigen::Isometry3d& T_base_camera,
                            const PlaceQueryParams& params) {
  params.ValidateOrThrow();
  PlaceQueryResult result;
  auto t0 = Clock::now();
  const ImageFeatures f = ExtractFeatures(grey, db.params.features);
  result.features = static_cast<int>(f.keypoints.size());
  result.timings.extract_ms = MsSince(t0);

  t0 = Clock::now();
  const std::vector<int> words = db.vocabulary->Assign(f.descriptors);
  result.timings.assign_ms = MsSince(t0);

  t0 = Clock::now();
  const std::vector<ScoredImage> scored = db.index->Score(db.index->ModelVector(words), params.score, params.normalize);
  result.timings.score_ms = MsSince(t0);

  t0 = Clock::now();
  const int n_short = std::min<int>(params.rerank ? params.shortlist : params.top, static_cast<int>(scored.size()));
  std::vector<PlaceCandidate> cands;
  std::vector<std::vector<cv::DMatch>> inlier_matches;
  for (int c = 0; c < n_short; ++c) {
    PlaceCandidate pc;
    pc.image = scored[c].image;
    pc.score = scored[c].score;
    const PlaceImage& im = db.images[pc.image];
    std::vector<cv::DMatch> m;
    if (params.rerank || params.estimate_pose) m = MatchDescriptors(f.descriptors, im.descriptors, db.params.features.type, params.match);
    pc.matches = static_cast<int>(m.size());
    if (params.rerank) {
      OrientationCheck check = CheckOrientations(f.keypoints, im.keypoints, m, params.orientation);
      m = std::move(check.inliers);
    }
    pc.inliers = static_cast<int>(m.size());
    cands.push_back(pc);
    inlier_matches.push_back(std::move(m));
  }
  std::vector<int> order(cands.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  if (params.rerank)
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cands[a].inliers > cands[b].inliers; });
  order.resize(std::min<std::size_t>(order.size(), params.top));
  result.timings.rerank_ms = MsSince(t0);

  t0 = Clock::now();
  const Eigen::Isometry3d T_camera_base = T_base_camera.inverse();
  for (int i : order) {
    PlaceCandidate pc = cands[i];
    const PlaceImage& im = db.images[pc.image];
    pc.T_world_camera = im.T_world_camera;
    if (params.estimate_pose) {
      std::vector<cv::Point2f> qpx, dpx;
      std::vector<float> depth;
      for (const cv::DMatch& m : inlier_matches[i]) {
        qpx.push_back(f.keypoints[m.queryIdx].pt);
        dpx.push_back(im.keypoints[m.trainIdx].pt);
        depth.push_back(im.depth_m[m.trainIdx]);
      }
      pc.relative = EstimateRelativePose(qpx, dpx, depth, db.intrinsics, params.pose);
      if (pc.relative.pnp_ok) {
        pc.source = PoseSource::kPnp;
        pc.T_world_camera = im.T_world_camera * pc.relative.T_db_query;
      } else if (pc.relative.essential_ok) {
        pc.source = PoseSource::kEssential;
        pc.T_world_camera.linear() = im.T_world_camera.linear() * pc.relative.R_db_query;
      }
    }
    pc.T_world_base = pc.T_world_camera * T_camera_base;
    result.top.push_back(pc);
  }
  result.timings.pose_ms = MsSince(t0);
  return result;
}

}  // namespace simloc
