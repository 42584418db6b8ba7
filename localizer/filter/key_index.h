// KeyIndex: dense ids 0, 1, 2, ... for 64-bit keys (cell and bin keys of particles) in the order the keys are
// first seen, in a flat open-addressing table (linear probing, a multiplicative hash). The clustering and the KLD
// bin count insert one key per particle; for 500,000 particles this is several times faster than
// std::unordered_map, whose every insert allocates a node. The key ~0 (all bits set) is reserved.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace simloc {

class KeyIndex {
 public:
  static constexpr uint64_t kReserved = ~uint64_t{0};

  // Room for about `expected` keys before the table grows.
  explicit KeyIndex(std::size_t expected = 16);

  // The id of `key`, giving it the next id when it is new (`inserted` says so). key must not be kReserved.
  uint32_t Insert(uint64_t key, bool& inserted);
  uint32_t Insert(uint64_t key) {
    bool inserted = false;
    return Insert(key, inserted);
  }
  // The id of key, or -1 when it was never inserted.
  int64_t Find(uint64_t key) const;
  std::size_t size() const { return size_; }

 private:
  std::size_t Slot(uint64_t key) const { return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift_); }
  void Grow();

  std::vector<uint64_t> keys_;
  std::vector<uint32_t> ids_;
  std::size_t size_ = 0;
  int shift_ = 60;
};

}  // namespace simloc
