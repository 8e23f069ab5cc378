// A FIFO ring of fixed capacity over storage the caller provides (an arena slice, a static
// array): push_back on a full ring returns FixedStatus::full and leaves it unchanged, so what
// "full" means is the caller's decision (the engine drops neighbour candidates and counts them).
// No heap, no exceptions, trivially copyable element types only. StaticRing<T, N> owns N slots.
#pragma once
#include <cstddef>
#include <type_traits>

#include "burin/base/fixed_status.hpp"

namespace burin {

template <class T>
class FixedRing {
  static_assert(std::is_trivially_copyable_v<T>, "slots are reused by plain assignment");

 public:
  FixedRing() = default;
  FixedRing(T* storage, std::size_t capacity) { reset(storage, capacity); }
  FixedRing(const FixedRing&) = delete;  // two rings over one storage would corrupt each other
  FixedRing& operator=(const FixedRing&) = delete;

  // Re-points the ring at new storage, empty (a null storage gets capacity 0).
  void reset(T* storage, std::size_t capacity) {
    data_ = storage;
    capacity_ = storage == nullptr ? 0 : capacity;
    clear();
  }
  void clear() { head_ = size_ = high_water_ = 0; }

  FixedStatus push_back(const T& v) {
    if (size_ == capacity_) return FixedStatus::full;
    data_[slot(size_)] = v;
    if (++size_ > high_water_) high_water_ = size_;
    return FixedStatus::ok;
  }
  FixedStatus pop_front(T& out) {
    if (size_ == 0) return FixedStatus::empty;
    out = data_[head_];
    head_ = slot(1);
    --size_;
    return FixedStatus::ok;
  }
  // i-th element from the front (oldest); i < size().
  const T& operator[](std::size_t i) const { return data_[slot(i)]; }
  T& operator[](std::size_t i) { return data_[slot(i)]; }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == capacity_; }
  std::size_t high_water() const { return high_water_; }  // largest size() since clear()

 private:
  // head + i wrapped without a division (i <= capacity).
  std::size_t slot(std::size_t i) const {
    const std::size_t s = head_ + i;
    return s >= capacity_ ? s - capacity_ : s;
  }
  T* data_ = nullptr;
  std::size_t capacity_ = 0, head_ = 0, size_ = 0, high_water_ = 0;
};

template <class T, std::size_t N>
class StaticRing : public FixedRing<T> {
 public:
  StaticRing() : FixedRing<T>(storage_, N) {}

 private:
  T storage_[N];
};

}  // namespace burin
