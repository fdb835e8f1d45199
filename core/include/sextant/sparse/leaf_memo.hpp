#pragma once
// The values of the deepest level's leaves below one propagated node, by
// observation (SparseEngine::original_leaf).
//
// Why a leaf's value depends on its observation alone: a leaf's weights are
// the propagated node's prior weights times the likelihoods of the leaf's
// observation over the node's propagated particles, its value is a mean over
// those same particles, and nothing is drawn below it. So the C leaves of a
// node that drew equal observations have equal values, and one computation
// serves them all. Equal means the same bytes: then the computation is the
// same, operation for operation, and so is every bit of its result. (Two
// observations that compare equal but differ in their bytes, 0.0 and -0.0,
// are simply computed twice.)
//
// Where it pays: models whose observations repeat. A RockSample move always
// observes "none" and a check one of two readings, so its 100 leaves per
// action take one or two computations; Tiger's two sounds and a tabular
// model's symbols likewise. Continuous observations (the beacon readings)
// never repeat, and each leaf then costs one comparison more.
#include <array>
#include <cstdint>
#include <cstring>

namespace sextant::sparse {

template <typename Observation, typename Value>
class LeafMemo {
 public:
  static constexpr int kEntries = 4;

  // Forgets every entry: the node's propagated particles changed.
  void clear() { count_ = 0; }

  // The value of a leaf with observation z under action a, if held; `failed`
  // is what the computation reported (every likelihood zero).
  const Value* find(int action, const Observation& z, bool& failed) const {
    for (int e = 0; e < count_; ++e) {
      const Entry& entry = entries_[static_cast<std::size_t>(e)];
      if (entry.action == action && std::memcmp(&entry.z, &z, sizeof(Observation)) == 0) {
        failed = entry.failed;
        return &entry.value;
      }
    }
    return nullptr;
  }

  // Holds a computed value; when full, the oldest entry makes room.
  void add(int action, const Observation& z, const Value& value, bool failed) {
    int slot = next_;
    if (count_ < kEntries) {
      slot = count_++;
    } else {
      next_ = (next_ + 1) % kEntries;
    }
    Entry& entry = entries_[static_cast<std::size_t>(slot)];
    std::memcpy(&entry.z, &z, sizeof(Observation));
    entry.action = action;
    entry.value = value;
    entry.failed = failed;
  }

 private:
  struct Entry {
    Observation z{};
    Value value{};
    int action = -1;
    bool failed = false;
  };
  std::array<Entry, kEntries> entries_{};
  int count_ = 0;
  int next_ = 0;  // the entry a full memo replaces next
};

}  // namespace sextant::sparse
