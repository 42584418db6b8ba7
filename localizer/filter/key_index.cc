// Flat open-addressing key -> dense id table (see key_index.h).
#include "localizer/filter/key_index.h"

#include <stdexcept>

namespace simloc {

KeyIndex::KeyIndex(std::size_t expected) {
  std::size_t capacity = 16;
  int bits = 4;
  while (capacity < 2 * expected) capacity <<= 1, ++bits;
  keys_.assign(capacity, kReserved);
  ids_.assign(capacity, 0);
  shift_ = 64 - bits;
}

uint32_t KeyIndex::Insert(uint64_t key, bool& inserted) {
  if (key == kReserved) throw std::invalid_argument("KeyIndex::Insert: the key ~0 is reserved");
  if (2 * (size_ + 1) > keys_.size()) Grow();
  const std::size_t mask = keys_.size() - 1;
  for (std::size_t s = Slot(key);; s = (s + 1) & mask) {
    if (keys_[s] == key) {
      inserted = false;
      return ids_[s];
    }
    if (keys_[s] == kReserved) {
      keys_[s] = key;
      ids_[s] = static_cast<uint32_t>(size_);
      inserted = true;
      return static_cast<uint32_t>(size_++);
    }
  }
}

int64_t KeyIndex::Find(uint64_t key) const {
  if (key == kReserved) return -1;
  const std::size_t mask = keys_.size() - 1;
  for (std::size_t s = Slot(key);; s = (s + 1) & mask) {
    if (keys_[s] == key) return ids_[s];
    if (keys_[s] == kReserved) return -1;
  }
}

void KeyIndex::Grow() {
  std::vector<uint64_t> old_keys = std::move(keys_);
  std::vector<uint32_t> old_ids = std::move(ids_);
  keys_.assign(2 * old_keys.size(), kReserved);
  ids_.assign(keys_.size(), 0);
  --shift_;
  const std::size_t mask = keys_.size() - 1;
  for (std::size_t o = 0; o < old_keys.size(); ++o) {
    if (old_keys[o] == kReserved) continue;
    std::size_t s = Slot(old_keys[o]);
    while (keys_[s] != kReserved) s = (s + 1) & mask;
    keys_[s] = old_keys[o];
    ids_[s] = old_ids[o];
  }
}

}  // namespace simloc
