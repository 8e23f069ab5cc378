// A vector of fixed capacity over storage the caller provides: push_back on a full vector
// returns FixedStatus::full and leaves it unchanged. No heap, no exceptions, trivially copyable
// element types only. StaticVector<T, N> owns N slots.
#pragma once
#include <cstddef>
#include <type_traits>

#include "burin/base/fixed_status.hpp"

namespace burin {

template <class T>
class FixedVector {
  static_assert(std::is_trivially_copyable_v<T>, "slots are reused by plain assignment");

 public:
  FixedVector() = default;
  FixedVector(T* storage, std::size_t capacity) { reset(storage, capacity); }
  FixedVector(const FixedVector&) = delete;  // two vectors over one storage
  FixedVector& operator=(const FixedVector&) = delete;

  void reset(T* storage, std::size_t capacity) {
    data_ = storage;
    capacity_ = storage == nullptr ? 0 : capacity;
    size_ = 0;
  }
  void clear() { size_ = 0; }

  FixedStatus push_back(const T& v) {
    if (size_ == capacity_) return FixedStatus::full;
    data_[size_++] = v;
    return FixedStatus::ok;
  }
  FixedStatus pop_back(T& out) {
    if (size_ == 0) return FixedStatus::empty;
    out = data_[--size_];
    return FixedStatus::ok;
  }
  // Keeps the first n elements (n <= size()).
  void truncate(std::size_t n) {
    if (n < size_) size_ = n;
  }

  const T& operator[](std::size_t i) const { return data_[i]; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  T* data() { return data_; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == capacity_; }

 private:
  T* data_ = nullptr;
  std::size_t capacity_ = 0, size_ = 0;
};

template <class T, std::size_t N>
class StaticVector : public FixedVector<T> {
 public:
  StaticVector() : FixedVector<T>(storage_, N) {}

 private:
  T storage_[N];
};

}  // namespace burin
