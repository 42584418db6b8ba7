// KeyIndex: dense ids in first-insertion order, found again after the table grows, the reserved key refused.
#include "localizer/filter/key_index.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <unordered_map>

namespace simloc {
namespace {

TEST(KeyIndexTest, IdsFollowFirstInsertionAndSurviveGrowth) {
  KeyIndex index(4);  // grows many times below
  std::unordered_map<uint64_t, uint32_t> reference;
  std::mt19937_64 rng(11);
  for (int n = 0; n < 200000; ++n) {
    // Few distinct keys with structured bits (as cell keys have), each seen many times.
    const uint64_t key = (rng() % 50000) << 21 | 7;
    bool inserted = false;
    const uint32_t id = index.Insert(key, inserted);
    auto [it, fresh] = reference.try_emplace(key, static_cast<uint32_t>(reference.size()));
    ASSERT_EQ(inserted, fresh);
    ASSERT_EQ(id, it->second);
  }
  EXPECT_EQ(index.size(), reference.size());
  for (const auto& [key, id] : reference) EXPECT_EQ(index.Find(key), static_cast<int64_t>(id));
  EXPECT_EQ(index.Find(123), -1);
  EXPECT_EQ(index.Find(KeyIndex::kReserved), -1);
}

TEST(KeyIndexTest, ReservedKeyIsRefused) {
  KeyIndex index;
  EXPECT_THROW(index.Insert(KeyIndex::kReserved), std::invalid_argument);
  EXPECT_EQ(index.Insert(0), 0u);
  EXPECT_EQ(index.Insert(0), 0u);
  EXPECT_EQ(index.Insert(1), 1u);
  EXPECT_EQ(index.size(), 2u);
}

}  // namespace
}  // namespace simloc
