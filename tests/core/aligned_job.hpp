// Job bytes in an 8-aligned buffer, as the firmware receives them (the reader reads in place),
// and the CRC of bytes a test has changed.
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

#include "burin/core/job.hpp"

namespace burin {

struct Aligned {
  std::vector<double> storage;
  std::size_t size;
  explicit Aligned(const std::vector<std::uint8_t>& b) : storage(b.size() / 8 + 1), size(b.size()) {
    std::memcpy(storage.data(), b.data(), b.size());
  }
  std::uint8_t* data() { return reinterpret_cast<std::uint8_t*>(storage.data()); }
};

// The job's CRC after a test changed its bytes (so that the damage meets the other checks).
inline void recrc(std::vector<std::uint8_t>& b) {
  std::uint32_t crc = core::crc32_update(0, b.data(), 28);
  crc = core::crc32_update(crc, b.data() + core::kJobHeaderBytes, b.size() - core::kJobHeaderBytes);
  std::memcpy(b.data() + 28, &crc, 4);
}

}  // namespace burin
