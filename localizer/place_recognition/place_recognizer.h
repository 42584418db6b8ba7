// Coarse place recognition (the coarse-to-fine paper, Sec. III): a query image's features -> words -> tf-idf
// model vector -> the database images scored by Eq. 5 or Eq. 6 through the inverted index -> the best
// `shortlist` re-ranked by the number of orientation-consistent matches (Sec. III-E) -> the top 3, each with
// the relative pose to its database image (essential matrix and PnP on the database depth) and from it the
// query camera's and the robot base's pose in the world. Timings per stage are returned with the result.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "localizer/place_recognition/geometric_check.h"
#include "localizer/place_recognition/place_database.h"
#include "localizer/place_recognition/relative_pose.h"

namespace simloc {

struct PlaceQueryParams {
  SimilarityScore score = SimilarityScore::kInnerProduct;
  bool normalize = false;   // unit-length model vectors before scoring (InvertedIndex::Score)
  bool rerank = true;       // orientation re-ranking of the shortlist; false: the top by score
  int shortlist = 10;       // images re-ranked (and matched)
  int top = 3;
  bool estimate_pose = true;
  MatchParams match;
  OrientationCheckParams orientation;
  RelativePoseParams pose;
  void ValidateOrThrow() const;
};

enum class PoseSource { kNone, kPnp, kEssential };
const char* PoseSourceName(PoseSource source);  // "none", "pnp", "essential"

struct PlaceCandidate {
  int image = -1;         // index into PlaceDatabase::images
  double score = 0.0;     // Eq. 5 / Eq. 6
  int matches = 0;        // ratio-test matches
  int inliers = 0;        // orientation-consistent matches (= matches when rerank is off)
  RelativePose relative;
  // kPnp: the metric PnP pose; kEssential: the essential rotation at the database camera's position (no scale);
  // kNone: the database camera's pose itself.
  PoseSource source = PoseSource::kNone;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
};

struct PlaceQueryTimings {
  double extract_ms = 0, assign_ms = 0, score_ms = 0, rerank_ms = 0, pose_ms = 0;
  double total_ms() const { return extract_ms + assign_ms + score_ms + rerank_ms + pose_ms; }
};

struct PlaceQueryResult {
  int features = 0;
  std::vector<PlaceCandidate> top;  // best first, at most params.top
  PlaceQueryTimings timings;
};

// The query image must come from the database's camera (its intrinsics; T_base_camera may differ, e.g. a
// pitched mount: `T_base_camera` is the query's).
PlaceQueryResult QueryPlace(const PlaceDatabase& db, const cv::Mat& grey, const Eigen::Isometry3d& T_base_camera,
                            const PlaceQueryParams& params);
PlaceQueryResult QueryPlace(const PlaceDatabase& db, const Image& image, const PlaceQueryParams& params);

}  // namespace simloc
