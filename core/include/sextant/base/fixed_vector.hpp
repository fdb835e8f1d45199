#pragma once
// A vector with inline storage and a compile-time capacity (ETL's
// etl::vector). push_back on a full vector returns false and leaves the vector
// unchanged: the caller decides what a full container means.
#include <array>
#include <cstddef>
#include <span>

#include "sextant/base/panic.hpp"

namespace sextant {

template <typename T, std::size_t Capacity>
class FixedVector {
 public:
  static constexpr std::size_t capacity() { return Capacity; }

  [[nodiscard]] bool push_back(const T& value) {
    if (size_ == Capacity) return false;
    data_[size_++] = value;
    return true;
  }
  void pop_back() {
    SEXTANT_CHECK(size_ > 0);
    --size_;
  }
  void clear() { size_ = 0; }
  // Grows or shrinks to n elements (new ones value-initialised); false if n > Capacity.
  [[nodiscard]] bool resize(std::size_t n) {
    if (n > Capacity) return false;
    for (std::size_t i = size_; i < n; ++i) data_[i] = T{};
    size_ = n;
    return true;
  }

  T& operator[](std::size_t i) {
    SEXTANT_CHECK(i < size_);
    return data_[i];
  }
  const T& operator[](std::size_t i) const {
    SEXTANT_CHECK(i < size_);
    return data_[i];
  }
  T& back() { return (*this)[size_ - 1]; }

  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] bool full() const { return size_ == Capacity; }

  T* begin() { return data_.data(); }
  T* end() { return data_.data() + size_; }
  const T* begin() const { return data_.data(); }
  const T* end() const { return data_.data() + size_; }
  std::span<T> span() { return {data_.data(), size_}; }
  std::span<const T> span() const { return {data_.data(), size_}; }

 private:
  std::array<T, Capacity> data_{};
  std::size_t size_ = 0;
};

}  // namespace sextant
