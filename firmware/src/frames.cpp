#include "frames.hpp"

#include <cstring>

#include "board.h"
#include "burin/core/job.hpp"

namespace burin::fw {

namespace {
void put(const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) board_uart_put(p[i]);
}
}  // namespace

Frame::Frame(wire::FrameType type, std::uint32_t payload_bytes) {
  board_uart_put(wire::kSync);
  std::uint8_t head[5];
  head[0] = static_cast<std::uint8_t>(type);
  wire::put_u32(head + 1, payload_bytes);
  put(head, sizeof head);
  crc_ = crc32_update(0, head, sizeof head);
}

void Frame::bytes(const std::uint8_t* p, std::size_t n) {
  put(p, n);
  crc_ = crc32_update(crc_, p, n);
}

void Frame::u16(std::uint16_t v) {
  std::uint8_t b[2];
  wire::put_u16(b, v);
  bytes(b, 2);
}

void Frame::u32(std::uint32_t v) {
  std::uint8_t b[4];
  wire::put_u32(b, v);
  bytes(b, 4);
}

void Frame::f32(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  u32(u);
}

Frame::~Frame() {
  std::uint8_t b[4];
  wire::put_u32(b, crc_);
  put(b, 4);
}

}  // namespace burin::fw
