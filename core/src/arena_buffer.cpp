#include "burin/core/arena_buffer.hpp"

#include <sys/mman.h>

#include <new>
#include <utility>

namespace burin::core {

namespace {
constexpr std::size_t kMapThreshold = std::size_t(2) << 20;  // one huge page
}

ArenaBuffer::ArenaBuffer(std::size_t bytes) : size_(bytes) {
  if (bytes < kMapThreshold) {
    data_ = ::operator new(bytes == 0 ? 1 : bytes);
    return;
  }
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  ::madvise(p, bytes, MADV_HUGEPAGE);  // a hint: failure only costs speed
  data_ = p;
  mapped_ = true;
}

ArenaBuffer::~ArenaBuffer() {
  release();
}

ArenaBuffer::ArenaBuffer(ArenaBuffer&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      mapped_(std::exchange(other.mapped_, false)) {}

ArenaBuffer& ArenaBuffer::operator=(ArenaBuffer&& other) noexcept {
  if (this != &other) {
    release();
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, false);
  }
  return *this;
}

void ArenaBuffer::release() {
  if (data_ == nullptr) return;
  if (mapped_)
    ::munmap(data_, size_);
  else
    ::operator delete(data_);
  data_ = nullptr;
}

}  // namespace burin::core
