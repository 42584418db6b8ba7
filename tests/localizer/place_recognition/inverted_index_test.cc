// tf-idf model vectors (Eqs. 3-4) and the two scores (Eqs. 5-6) on a hand-made corpus.
#include "localizer/place_recognition/inverted_index.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localizer/common/input_error.h"

namespace simloc {
namespace {

constexpr double kTol = 1e-12;

// Four words, three images: word 0 only in image 0, words 1 and 2 in two images each, word 3 only in image 2.
InvertedIndex Corpus() { return InvertedIndex(4, {{0, 0, 1}, {1, 2}, {2, 3, 3, 3}}); }

TEST(InvertedIndexTest, IdfIsLogOfImagesOverImagesWithTheWord) {
  const InvertedIndex index = Corpus();
  EXPECT_NEAR(index.Idf(0), std::log(3.0), kTol);
  EXPECT_NEAR(index.Idf(1), std::log(1.5), kTol);
  EXPECT_NEAR(index.Idf(2), std::log(1.5), kTol);
  EXPECT_NEAR(index.Idf(3), std::log(3.0), kTol);
}

TEST(InvertedIndexTest, ModelVectorIsTermFrequencyTimesIdf) {
  const InvertedIndex index = Corpus();
  const std::vector<WordWeight>& v0 = index.ImageVector(0);
  ASSERT_EQ(v0.size(), 2u);
  EXPECT_EQ(v0[0].word, 0);
  EXPECT_NEAR(v0[0].weight, 2.0 / 3.0 * std::log(3.0), kTol);
  EXPECT_EQ(v0[1].word, 1);
  EXPECT_NEAR(v0[1].weight, 1.0 / 3.0 * std::log(1.5), kTol);
  const std::vector<WordWeight> v2 = index.ModelVector({2, 3, 3, 3});
  ASSERT_EQ(v2.size(), 2u);
  EXPECT_NEAR(v2[1].weight, 0.75 * std::log(3.0), kTol);
}

TEST(InvertedIndexTest, InnerProductScoreIsEq5) {
  const InvertedIndex index = Corpus();
  const std::vector<WordWeight> q = index.ModelVector({0, 1, 1});  // tf 1/3, 2/3
  const std::vector<ScoredImage> s = index.Score(q, SimilarityScore::kInnerProduct);
  ASSERT_EQ(s.size(), 2u);  // image 2 shares no word
  const double l3 = std::log(3.0), l15 = std::log(1.5);
  const double s0 = (1.0 / 3 * l3) * (2.0 / 3 * l3) + (2.0 / 3 * l15) * (1.0 / 3 * l15);
  const double s1 = (2.0 / 3 * l15) * (0.5 * l15);
  EXPECT_EQ(s[0].image, 0);
  EXPECT_NEAR(s[0].score, s0, kTol);
  EXPECT_EQ(s[1].image, 1);
  EXPECT_NEAR(s[1].score, s1, kTol);
}

TEST(InvertedIndexTest, MinFrequencyScoreIsEq6) {
  const InvertedIndex index = Corpus();
  const std::vector<WordWeight> q = index.ModelVector({0, 1, 1});
  const std::vector<ScoredImage> s = index.Score(q, SimilarityScore::kMinFrequency);
  ASSERT_EQ(s.size(), 2u);
  const double l3 = std::log(3.0), l15 = std::log(1.5);
  EXPECT_EQ(s[0].image, 0);
  EXPECT_NEAR(s[0].score, 1.0 / 3 * l3 + 1.0 / 3 * l15, kTol);
  EXPECT_EQ(s[1].image, 1);
  EXPECT_NEAR(s[1].score, 0.5 * l15, kTol);
}

TEST(InvertedIndexTest, TheTwoScoresCanRankDifferently) {
  // Words 0, 1 and 2 each in two of four images (same idf). Query tf (0.6, 0.4): the inner product prefers
  // image 0, all word 0 (0.6 against 0.5), the min-frequency score image 1, half and half (0.9 against 0.6).
  const InvertedIndex index(4, {{0}, {0, 1}, {1, 2}, {2, 3}});
  const std::vector<WordWeight> q = index.ModelVector({0, 0, 0, 1, 1});
  EXPECT_EQ(index.Score(q, SimilarityScore::kInnerProduct).front().image, 0);
  EXPECT_EQ(index.Score(q, SimilarityScore::kMinFrequency).front().image, 1);
}

TEST(InvertedIndexTest, NormalizedScoresAreTheCosineAndTheHistogramIntersection) {
  const InvertedIndex index = Corpus();
  const std::vector<WordWeight> q = index.ModelVector({0, 1, 1});
  const auto norm2 = [](const std::vector<WordWeight>& v) {
    double s = 0;
    for (const WordWeight& w : v) s += w.weight * w.weight;
    return std::sqrt(s);
  };
  const std::vector<ScoredImage> raw = index.Score(q, SimilarityScore::kInnerProduct);
  const std::vector<ScoredImage> cos = index.Score(q, SimilarityScore::kInnerProduct, true);
  ASSERT_EQ(cos.size(), raw.size());
  for (const ScoredImage& c : cos) {
    double r = 0;
    for (const ScoredImage& x : raw)
      if (x.image == c.image) r = x.score;
    EXPECT_NEAR(c.score, r / (norm2(q) * norm2(index.ImageVector(c.image))), kTol);
    EXPECT_LE(c.score, 1.0 + kTol);
  }
  // The query's own vector scores 1 against itself with both.
  const InvertedIndex self(4, {{0, 0, 1}, {1, 2}, {2, 3, 3, 3}});
  const std::vector<WordWeight> v2 = self.ModelVector({2, 3, 3, 3});
  EXPECT_NEAR(self.Score(v2, SimilarityScore::kInnerProduct, true).front().score, 1.0, kTol);
  EXPECT_NEAR(self.Score(v2, SimilarityScore::kMinFrequency, true).front().score, 1.0, kTol);
  EXPECT_EQ(self.Score(v2, SimilarityScore::kMinFrequency, true).front().image, 2);
}

TEST(InvertedIndexTest, AWordInEveryImageCarriesNoWeight) {
  const InvertedIndex index(2, {{0, 1}, {0}});
  EXPECT_NEAR(index.Idf(0), 0.0, kTol);
  EXPECT_TRUE(index.Score(index.ModelVector({0, 0}), SimilarityScore::kInnerProduct).empty());
}

TEST(InvertedIndexTest, BadInput) {
  EXPECT_THROW(InvertedIndex(2, {{0, 5}}), std::invalid_argument);
  EXPECT_THROW(ParseSimilarityScore("cosine"), InputError);
  EXPECT_EQ(ParseSimilarityScore("min_frequency"), SimilarityScore::kMinFrequency);
}

}  // namespace
}  // namespace simloc
