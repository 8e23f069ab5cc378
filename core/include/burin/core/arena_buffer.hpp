// Memory for one engine run, owned by the host (the engine itself never allocates). Large
// buffers come straight from the kernel and are marked for transparent huge pages: a big
// hatching job touches tens of MB of arena once, and 4 KiB first-touch faults cost ~10 us each
// on this class of virtual machine (measured: 20 MB touched in 51 ms, 7-32 ms with huge pages).
#pragma once
#include <cstddef>

namespace burin::core {

class ArenaBuffer {
 public:
  ArenaBuffer() = default;
  explicit ArenaBuffer(std::size_t bytes);  // throws std::bad_alloc when the memory is refused
  ~ArenaBuffer();
  ArenaBuffer(ArenaBuffer&& other) noexcept;
  ArenaBuffer& operator=(ArenaBuffer&& other) noexcept;
  ArenaBuffer(const ArenaBuffer&) = delete;
  ArenaBuffer& operator=(const ArenaBuffer&) = delete;

  void* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  void release();
  void* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;  // from mmap (else operator new)
};

}  // namespace burin::core
