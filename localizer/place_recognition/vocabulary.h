// Vocabulary: the visual words of place recognition. Float descriptors (SIFT): k-means (cv::kmeans, k-means++
// seeding) on the database's descriptors, word assignment by a FLANN k-d tree over the centres. Binary
// descriptors (ORB): k-majority in Hamming space (Grana et al. 2013: centres are the bitwise majority of their
// members; k-means's mean is meaningless for bits), word assignment by exact Hamming search. Deterministic for a
// seed (the OpenCV RNG and the k-d tree's randomisation are seeded from it).
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/flann.hpp>
#include <vector>

#include "localizer/place_recognition/features.h"

namespace simloc {

struct VocabularyParams {
  int words = 2048;                     // k; fewer when the database has fewer descriptors
  int max_train_descriptors = 60000;    // a seeded random subset of at most this many trains the words
  int iterations = 12;                  // k-means / k-majority iterations
  int kdtree_trees = 4;                 // FLANN randomised k-d trees (float only)
  int kdtree_checks = 64;               // leaves visited per query (float only)
  uint64_t seed = 1;
  void ValidateOrThrow() const;
};

class Vocabulary {
 public:
  // Trains on `descriptors` (one row each; CV_32F for kSift, CV_8U for kOrb). Throws std::invalid_argument
  // when there are no descriptors or the type does not match.
  static Vocabulary Train(const cv::Mat& descriptors, FeatureType type, const VocabularyParams& params);
  // From stored centres (a database file).
  Vocabulary(FeatureType type, cv::Mat centers, const VocabularyParams& params);
  Vocabulary(Vocabulary&&) = default;
  Vocabulary& operator=(Vocabulary&&) = default;

  // The word of each descriptor row (nearest centre; approximate for float).
  std::vector<int> Assign(const cv::Mat& descriptors) const;
  int size() const { return centers_.rows; }
  FeatureType type() const { return type_; }
  const cv::Mat& centers() const { return centers_; }
  const VocabularyParams& params() const { return params_; }

 private:
  FeatureType type_;
  cv::Mat centers_;
  VocabularyParams params_;
  std::unique_ptr<cv::flann::Index> index_;  // float only
};

}  // namespace simloc
