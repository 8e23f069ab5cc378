// Writing reply frames (burin/core/wire.hpp) to the UART as they are produced: the CRC runs
// along with the bytes, so no frame is ever buffered whole. The head comes from the frame
// table (burin/core/wire_frames.hpp), the tail (points, a name, G-code lines) is streamed.
#pragma once
#include <cstddef>
#include <cstdint>

#include "burin/core/wire_frames.hpp"

namespace burin::fw {

class Frame {
 public:
  // Sends the header and the head: `head` holds the table's fields by index (nullptr for a
  // frame without a head); `tail_bytes` follow through bytes()/f32().
  Frame(core::wire::FrameType type, const std::uint32_t* head, std::uint32_t tail_bytes = 0);
  void bytes(const std::uint8_t* p, std::size_t n);
  void u8(std::uint8_t v) { bytes(&v, 1); }
  void u32(std::uint32_t v);
  void f32(float v);
  ~Frame();  // sends the CRC

 private:
  std::uint32_t crc_ = 0;
};

}  // namespace burin::fw
