// Vocabulary training (k-means, k-majority) and word assignment (FLANN k-d tree, Hamming search).
#include "localizer/place_recognition/vocabulary.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <random>
#include <stdexcept>

#include "localizer/common/input_error.h"

namespace simloc {
namespace {

cv::Mat SubsetRows(const cv::Mat& rows, int max_rows, std::mt19937_64& rng) {
  if (rows.rows <= max_rows) return rows;
  std::vector<int> order(rows.rows);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(max_rows);
  std::sort(order.begin(), order.end());
  cv::Mat out(max_rows, rows.cols, rows.type());
  for (int i = 0; i < max_rows; ++i) rows.row(order[i]).copyTo(out.row(i));
  return out;
}

std::vector<int> NearestHamming(const cv::Mat& descriptors, const cv::Mat& centers) {
  std::vector<int> words(descriptors.rows, 0);
  if (descriptors.empty()) return words;
  cv::BFMatcher matcher(cv::NORM_HAMMING);
  std::vector<cv::DMatch> matches;
  matcher.match(descriptors, centers, matches);
  for (const cv::DMatch& m : matches) words[m.queryIdx] = m.trainIdx;
  return words;
}

cv::Mat KMajority(const cv::Mat& data, int k, int iterations, std::mt19937_64& rng) {
  std::vector<int> order(data.rows);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  cv::Mat centers(k, data.cols, CV_8U);
  for (int c = 0; c < k; ++c) data.row(order[c]).copyTo(centers.row(c));
  const int bits = data.cols * 8;
  for (int it = 0; it < iterations; ++it) {
    const std::vector<int> words = NearestHamming(data, centers);
    std::vector<int> counts(k, 0);
    std::vector<int> ones(static_cast<std::size_t>(k) * bits, 0);
    for (int i = 0; i < data.rows; ++i) {
      const int c = words[i];
      ++counts[c];
      const uint8_t* d = data.ptr<uint8_t>(i);
      int* o = &ones[static_cast<std::size_t>(c) * bits];
      for (int b = 0; b < bits; ++b) o[b] += (d[b / 8] >> (b % 8)) & 1;
    }
    for (int c = 0; c < k; ++c) {
      if (counts[c] == 0) {  // an empty word takes a random descriptor
        data.row(order[static_cast<std::size_t>(rng() % data.rows)]).copyTo(centers.row(c));
        continue;
      }
      uint8_t* out = centers.ptr<uint8_t>(c);
      const int* o = &ones[static_cast<std::size_t>(c) * bits];
      for (int byte = 0; byte < data.cols; ++byte) {
        uint8_t v = 0;
        for (int b = 0; b < 8; ++b)
          if (2 * o[byte * 8 + b] > counts[c]) v |= static_cast<uint8_t>(1u << b);
        out[byte] = v;
      }
    }
  }
  return centers;
}

}  // namespace

void VocabularyParams::ValidateOrThrow() const {
  if (words < 2 || words > 1000000) throw InputError("", 0, "words", "must be in [2, 1000000]");
  if (max_train_descriptors < words) throw InputError("", 0, "max_train_descriptors", "must be >= words");
  if (iterations < 1 || iterations > 1000) throw InputError("", 0, "iterations", "must be in [1, 1000]");
  if (kdtree_trees < 1 || kdtree_trees > 64) throw InputError("", 0, "kdtree_trees", "must be in [1, 64]");
  if (kdtree_checks < 1) throw InputError("", 0, "kdtree_checks", "must be >= 1");
}

Vocabulary Vocabulary::Train(const cv::Mat& descriptors, FeatureType type, const VocabularyParams& params) {
  params.ValidateOrThrow();
  if (descriptors.rows < 2) throw std::invalid_argument("Vocabulary::Train: need at least 2 descriptors");
  const bool is_float = type == FeatureType::kSift;
  if (descriptors.type() != (is_float ? CV_32F : CV_8U))
    throw std::invalid_argument("Vocabulary::Train: descriptor type does not match the feature type");
  std::mt19937_64 rng(params.seed);
  const cv::Mat data = SubsetRows(descriptors, params.max_train_descriptors, rng);
  const int k = std::min(params.words, data.rows);
  cv::Mat centers;
  if (is_float) {
    cv::theRNG().state = params.seed | 1u;
    cv::Mat labels;
    cv::kmeans(data, k, labels,
               cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, params.iterations, 1e-4), 1,
               cv::KMEANS_PP_CENTERS, centers);
  } else {
    centers = KMajority(data, k, params.iterations, rng);
  }
  return Vocabulary(type, centers, params);
}

Vocabulary::Vocabulary(FeatureType type, cv::Mat centers, const VocabularyParams& params)
    : type_(type), centers_(std::move(centers)), params_(params) {
  if (centers_.rows < 1) throw std::invalid_argument("Vocabulary: no centres");
  if (type_ == FeatureType::kSift) {
    if (centers_.type() != CV_32F) throw std::invalid_argument("Vocabulary: SIFT centres must be CV_32F");
    std::srand(static_cast<unsigned>(params_.seed));  // FLANN's k-d trees draw their splits from rand()
    index_ = std::make_unique<cv::flann::Index>(centers_, cv::flann::KDTreeIndexParams(params_.kdtree_trees),
                                                cvflann::FLANN_DIST_L2);
  } else if (centers_.type() != CV_8U) {
    throw std::invalid_argument("Vocabulary: ORB centres must be CV_8U");
  }
}

std::vector<int> Vocabulary::Assign(const cv::Mat& descriptors) const {
  if (descriptors.empty()) return {};
  if (descriptors.cols != centers_.cols || descriptors.type() != centers_.type())
    throw std::invalid_argument("Vocabulary::Assign: descriptors do not match the vocabulary");
  if (type_ == FeatureType::kOrb) return NearestHamming(descriptors, centers_);
  cv::Mat indices, dists;
  index_->knnSearch(descriptors, indices, dists, 1, cv::flann::SearchParams(params_.kdtree_checks));
  std::vector<int> words(descriptors.rows);
  for (int i = 0; i < descriptors.rows; ++i) words[i] = indices.at<int>(i, 0);
  return words;
}

}  // namespace simloc
