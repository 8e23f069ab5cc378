// Writing reply frames (burin/core/wire.hpp) to the UART as they are produced: the CRC runs
// along with the bytes, so no frame is ever buffered whole.
#pragma once
#include <cstddef>
#include <cstdint>

#include "burin/core/wire.hpp"

namespace burin::fw {

class Frame {
 public:
  Frame(wire::FrameType type, std::uint32_t payload_bytes);
  void bytes(const std::uint8_t* p, std::size_t n);
  void u8(std::uint8_t v) { bytes(&v, 1); }
  void u16(std::uint16_t v);
  void u32(std::uint32_t v);
  void f32(float v);
  ~Frame();  // sends the CRC

 private:
  std::uint32_t crc_ = 0;
};

}  // namespace burin::fw
