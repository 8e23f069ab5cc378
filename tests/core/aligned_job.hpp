// Job bytes in an 8-aligned buffer, as the firmware receives them (the reader reads in place).
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

namespace burin {

struct Aligned {
  std::vector<double> storage;
  std::size_t size;
  explicit Aligned(const std::vector<std::uint8_t>& b) : storage(b.size() / 8 + 1), size(b.size()) {
    std::memcpy(storage.data(), b.data(), b.size());
  }
  std::uint8_t* data() { return reinterpret_cast<std::uint8_t*>(storage.data()); }
};

}  // namespace burin
