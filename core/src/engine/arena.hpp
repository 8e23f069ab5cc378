// Bump allocation over one caller-owned buffer. With a null base it only measures, so that
// engine_bytes_needed() and the real carve run the very same layout code and agree exactly.
#pragma once
#include <cstddef>
#include <cstdint>

namespace burin::core::engine {

class Carver {
 public:
  static constexpr std::size_t kAlign = 64;

  // The first kAlign - 1 bytes are reserved for aligning the base, whatever its alignment, so
  // the measured size holds for any buffer.
  Carver(void* base, std::size_t capacity) : capacity_(capacity), used_(kAlign - 1) {
    if (base != nullptr) {
      const std::uintptr_t raw = reinterpret_cast<std::uintptr_t>(base);
      const std::uintptr_t aligned = (raw + kAlign - 1) / kAlign * kAlign;
      base_ = static_cast<std::byte*>(base) + (aligned - raw);
      used_ = aligned - raw;
      start_ = used_;
    }
  }

  // Room for `count` objects of trivial type T, 16-byte aligned; nullptr when measuring or
  // when the buffer is too small (overflowed() then turns true and stays true).
  template <class T>
  T* take(std::size_t count) {
    constexpr std::size_t align = alignof(T) < 16 ? 16 : alignof(T);
    if (count > (SIZE_MAX / 4) / sizeof(T)) {
      overflow_ = true;
      return nullptr;
    }
    const std::size_t rel = (used_ - start_ + align - 1) / align * align;
    const std::size_t offset = start_ + rel;
    used_ = offset + count * sizeof(T);
    if (base_ == nullptr) return nullptr;
    if (used_ > capacity_) {
      overflow_ = true;
      return nullptr;
    }
    return reinterpret_cast<T*>(base_ + (offset - start_));
  }
  // Bytes this layout needs in total (measuring) or has used of the buffer (carving).
  std::size_t used() const { return base_ == nullptr ? used_ : used_; }
  bool overflowed() const { return overflow_; }

 private:
  std::byte* base_ = nullptr;
  std::size_t capacity_;
  std::size_t used_;
  std::size_t start_ = kAlign - 1;
  bool overflow_ = false;
};

}  // namespace burin::core::engine
