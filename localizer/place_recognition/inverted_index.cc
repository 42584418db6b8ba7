// tf-idf model vectors, the inverted index and the scores of Eqs. 5 and 6.
#include "localizer/place_recognition/inverted_index.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "localizer/common/input_error.h"

namespace simloc {
namespace {

// Term frequencies n_i / n of a word list, sorted by word.
std::vector<WordWeight> TermFrequencies(const std::vector<int>& words, int vocabulary_size) {
  std::map<int, int> counts;
  for (int w : words) {
    if (w < 0 || w >= vocabulary_size) throw std::invalid_argument("InvertedIndex: word out of range");
    ++counts[w];
  }
  std::vector<WordWeight> tf;
  tf.reserve(counts.size());
  for (const auto& [w, n] : counts) tf.push_back({w, static_cast<double>(n) / static_cast<double>(words.size())});
  return tf;
}

}  // namespace

const char* SimilarityScoreName(SimilarityScore score) {
  return score == SimilarityScore::kInnerProduct ? "inner_product" : "min_frequency";
}

SimilarityScore ParseSimilarityScore(const std::string& name) {
  if (name == "inner_product") return SimilarityScore::kInnerProduct;
  if (name == "min_frequency") return SimilarityScore::kMinFrequency;
  throw InputError("", 0, "score", "unknown score '" + name + "' (known: inner_product, min_frequency)");
}

InvertedIndex::InvertedIndex(int vocabulary_size, const std::vector<std::vector<int>>& words_per_image) {
  if (vocabulary_size < 1) throw std::invalid_argument("InvertedIndex: empty vocabulary");
  const int n_images = static_cast<int>(words_per_image.size());
  std::vector<int> images_with(vocabulary_size, 0);
  std::vector<std::vector<WordWeight>> tfs(n_images);
  for (int j = 0; j < n_images; ++j) {
    tfs[j] = TermFrequencies(words_per_image[j], vocabulary_size);
    for (const WordWeight& t : tfs[j]) ++images_with[t.word];
  }
  idf_.assign(vocabulary_size, 0.0);
  for (int w = 0; w < vocabulary_size; ++w)
    if (images_with[w] > 0) idf_[w] = std::log(static_cast<double>(n_images) / images_with[w]);
  vectors_.resize(n_images);
  postings_.resize(vocabulary_size);
  for (int j = 0; j < n_images; ++j) {
    for (const WordWeight& t : tfs[j]) {
      const double v = t.weight * idf_[t.word];
      if (v <= 0.0) continue;
      vectors_[j].push_back({t.word, v});
      postings_[t.word].push_back({j, v});
    }
  }
  l1_.assign(n_images, 0.0);
  l2_.assign(n_images, 0.0);
  for (int j = 0; j < n_images; ++j) {
    for (const WordWeight& t : vectors_[j]) {
      l1_[j] += t.weight;
      l2_[j] += t.weight * t.weight;
    }
    l2_[j] = std::sqrt(l2_[j]);
  }
}

std::vector<WordWeight> InvertedIndex::ModelVector(const std::vector<int>& words) const {
  std::vector<WordWeight> v;
  if (words.empty()) return v;
  for (const WordWeight& t : TermFrequencies(words, vocabulary_size())) {
    const double w = t.weight * idf_[t.word];
    if (w > 0.0) v.push_back({t.word, w});
  }
  return v;
}

std::vector<ScoredImage> InvertedIndex::Score(const std::vector<WordWeight>& query, SimilarityScore score,
                                              bool normalize) const {
  const bool inner = score == SimilarityScore::kInnerProduct;
  double q_norm = 1.0;
  if (normalize) {
    double l1 = 0.0, l2 = 0.0;
    for (const WordWeight& q : query) {
      l1 += q.weight;
      l2 += q.weight * q.weight;
    }
    q_norm = inner ? std::sqrt(l2) : l1;
    if (!(q_norm > 0.0)) return {};
  }
  std::vector<double> acc(vectors_.size(), 0.0);
  for (const WordWeight& q : query) {
    if (q.word < 0 || q.word >= vocabulary_size()) throw std::invalid_argument("InvertedIndex::Score: bad word");
    const double qw = q.weight / q_norm;
    for (const Posting& p : postings_[q.word]) {
      const double pw = normalize ? p.weight / (inner ? l2_[p.image] : l1_[p.image]) : p.weight;
      acc[p.image] += inner ? qw * pw : std::min(qw, pw);
    }
  }
  std::vector<ScoredImage> out;
  for (int j = 0; j < static_cast<int>(acc.size()); ++j)
    if (acc[j] > 0.0) out.push_back({j, acc[j]});
  std::stable_sort(out.begin(), out.end(), [](const ScoredImage& a, const ScoredImage& b) { return a.score > b.score; });
  return out;
}

}  // namespace simloc
