#include "frames.hpp"

#include <cstring>

#include "board.h"
#include "burin/core/job.hpp"

using namespace burin::core;  // the engine, the job and the wire frames

namespace burin::fw {

namespace {
void put(const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) board_uart_put(p[i]);
}
}  // namespace

Frame::Frame(wire::FrameType type, const std::uint32_t* head, std::uint32_t tail_bytes) {
  const wire::FrameLayout& layout = wire::frame_layout(type);
  board_uart_put(wire::kSync);
  std::uint8_t start[5];
  start[0] = static_cast<std::uint8_t>(type);
  wire::put_u32(start + 1, layout.head_bytes + tail_bytes);
  put(start, sizeof start);
  crc_ = crc32_update(0, start, sizeof start);
  wire::encode_head(layout, head, [this](std::uint8_t b) { u8(b); });
}

void Frame::bytes(const std::uint8_t* p, std::size_t n) {
  put(p, n);
  crc_ = crc32_update(crc_, p, n);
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
