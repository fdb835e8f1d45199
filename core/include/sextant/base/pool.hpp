#pragma once
// A fixed-capacity object pool addressed by index handles (ETL's etl::pool,
// with indices instead of pointers: half the size on 64-bit hosts, and a tree
// stored in a pool can be copied or inspected without fixing up pointers).
// Exhaustion is an outcome the caller sees (an invalid handle and the
// `exhausted()` flag), never undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

#include "sextant/base/panic.hpp"

namespace sextant {

struct Handle {
  static constexpr std::uint32_t kInvalid = 0xFFFFFFFFu;
  std::uint32_t index = kInvalid;
  [[nodiscard]] constexpr bool valid() const { return index != kInvalid; }
  friend constexpr bool operator==(Handle, Handle) = default;
};

template <typename T, std::size_t Capacity>
class Pool {
  static_assert(Capacity > 0 && Capacity < Handle::kInvalid, "pool capacity out of range");

 public:
  static constexpr std::size_t capacity() { return Capacity; }

  // A handle to a value-initialised slot, or an invalid handle when full.
  Handle allocate() {
    std::uint32_t slot = Handle::kInvalid;
    if (free_head_ != Handle::kInvalid) {
      slot = free_head_;
      free_head_ = next_free_[slot];
    } else if (bump_ < Capacity) {
      slot = bump_++;
    } else {
      exhausted_ = true;
      return Handle{};
    }
    ::new (static_cast<void*>(storage_ + slot * sizeof(T))) T{};
    next_free_[slot] = kInUse;
    ++in_use_;
    if (in_use_ > high_water_) high_water_ = in_use_;
    return Handle{slot};
  }

  void release(Handle h) {
    SEXTANT_CHECK(owns(h));
    next_free_[h.index] = free_head_;
    free_head_ = h.index;
    --in_use_;
  }

  // Releases every slot in O(1).
  void clear() {
    bump_ = 0;
    free_head_ = Handle::kInvalid;
    in_use_ = 0;
    exhausted_ = false;
  }

  T& operator[](Handle h) {
    SEXTANT_CHECK(owns(h));
    return *std::launder(static_cast<T*>(static_cast<void*>(storage_ + h.index * sizeof(T))));
  }
  const T& operator[](Handle h) const {
    SEXTANT_CHECK(owns(h));
    return *std::launder(static_cast<const T*>(static_cast<const void*>(storage_ + h.index * sizeof(T))));
  }

  [[nodiscard]] bool owns(Handle h) const { return h.index < bump_ && next_free_[h.index] == kInUse; }
  [[nodiscard]] std::size_t size() const { return in_use_; }
  [[nodiscard]] std::size_t high_water() const { return high_water_; }
  // True once an allocation has failed since the last clear().
  [[nodiscard]] bool exhausted() const { return exhausted_; }

 private:
  static constexpr std::uint32_t kInUse = 0xFFFFFFFEu;

  // Raw storage, constructed slot by slot in allocate(): a pool of a million
  // nodes costs nothing until it is used (no up-front initialisation, and the
  // host's lazily mapped pages stay untouched). Slots and free-list entries
  // at or beyond bump_ are never read.
  static_assert(std::is_trivially_destructible_v<T>, "pool slots are reused without destruction");
  alignas(T) unsigned char storage_[sizeof(T) * Capacity];
  std::uint32_t next_free_[Capacity] = {};  // zeroed: cheap (4 bytes a slot), and keeps -Wmaybe-uninitialized quiet
  std::uint32_t bump_ = 0;
  std::uint32_t free_head_ = Handle::kInvalid;
  std::size_t in_use_ = 0;
  std::size_t high_water_ = 0;
  bool exhausted_ = false;
};

}  // namespace sextant
