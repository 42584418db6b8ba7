// InvertedIndex: the bag-of-words image model of the coarse-to-fine paper. Each database image is a model
// vector (Eq. 3) of tf-idf weights, v_i = tf_i * idf_i with tf_i = n_i / n (the word's share of the image's
// words, so images with many features are not favoured) and idf_i = log(N_I / N_i) (Eq. 4: N_I database
// images, N_i of them contain word i). Postings list, per word, the images that contain it with their weight,
// so a query touches only the images that share a word with it. Two similarity scores (Sec. III-D):
// kInnerProduct, Eq. 5, sum_i q_i * d_i; kMinFrequency, Eq. 6, sum_i min(q_i, d_i).
#pragma once

#include <string>
#include <vector>

namespace simloc {

enum class SimilarityScore { kInnerProduct, kMinFrequency };
const char* SimilarityScoreName(SimilarityScore score);  // "inner_product" (Eq. 5), "min_frequency" (Eq. 6)
// Throws InputError(key "score") for any other name.
SimilarityScore ParseSimilarityScore(const std::string& name);

struct WordWeight {
  int word = 0;
  double weight = 0.0;
};

struct ScoredImage {
  int image = 0;
  double score = 0.0;
};

class InvertedIndex {
 public:
  // words_per_image[j]: the word of every feature of database image j (any order, repeats count).
  InvertedIndex(int vocabulary_size, const std::vector<std::vector<int>>& words_per_image);

  // The model vector (Eq. 3) of an image with these words, sorted by word; words with idf 0 (in every image)
  // or in no database image drop out.
  std::vector<WordWeight> ModelVector(const std::vector<int>& words) const;
  // Every database image with a positive score, best first (ties: lower index first). normalize: both model
  // vectors are scaled to unit length first, L2 for Eq. 5 (the cosine) and L1 for Eq. 6 (histogram
  // intersection), so an image with many strong words does not outscore a better match by its length alone;
  // false: the paper's raw sums.
  std::vector<ScoredImage> Score(const std::vector<WordWeight>& query, SimilarityScore score,
                                 bool normalize = false) const;

  double Idf(int word) const { return idf_.at(word); }
  const std::vector<WordWeight>& ImageVector(int image) const { return vectors_.at(image); }
  int num_images() const { return static_cast<int>(vectors_.size()); }
  int vocabulary_size() const { return static_cast<int>(idf_.size()); }

 private:
  struct Posting {
    int image;
    double weight;
  };
  std::vector<double> idf_;
  std::vector<std::vector<WordWeight>> vectors_;
  std::vector<double> l1_, l2_;  // norms of vectors_
  std::vector<std::vector<Posting>> postings_;
};

}  // namespace simloc
