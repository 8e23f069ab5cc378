// The reply frames' payload layouts (burin/core/wire.hpp), written down once: the firmware
// encodes each frame's fixed part from this table and the host decodes and size-checks it from
// the same table. Freestanding (no heap, no <vector>/<string>): the firmware includes it.
//
// A payload is a fixed head (the fields below, little-endian, gaps are zero bytes) followed by
// a tail whose shape the frame's Tail says: nothing, `count` points of kPointBytes, a
// NUL-terminated name, or whole G-code lines.
#pragma once
#include <cstddef>
#include <cstdint>

#include "burin/core/wire.hpp"

namespace burin::core::wire {

enum class FieldType : std::uint8_t { u8, u16, u32 };

constexpr std::size_t field_bytes(FieldType t) {
  return t == FieldType::u8 ? 1 : t == FieldType::u16 ? 2 : 4;
}

struct FieldLayout {
  const char* name;
  std::uint8_t offset;
  FieldType type;
};

enum class Tail : std::uint8_t {
  none,    // the payload is exactly the head
  points,  // field 2 (points) counts the kPointBytes records after the head
  name,    // a NUL-terminated text after the head
  lines,   // one or more whole lines, each ending in '\n' (no head)
};

struct FrameLayout {
  FrameType type;
  const char* what;  // for messages: "end frame"
  std::uint8_t head_bytes;
  const FieldLayout* fields;
  std::uint8_t field_count;
  Tail tail;
};

// Field indices of each frame, in the order of its table below.
namespace job_field {
enum : std::uint8_t { status, shapes, arena_asked, arena_available, job_capacity, count };
}
namespace mark_field {
enum : std::uint8_t { shape, pen, points, count };
}
namespace shape_done_field {
enum : std::uint8_t { shape, status, marks, points, arena_used, arena_needed, count };
}
namespace end_field {
enum : std::uint8_t {
  status,
  static_bytes,
  job_bytes,
  arena_used,
  stack_bytes,
  ticks,
  tick_hz,
  count
};
}
namespace trap_field {
enum : std::uint8_t { code, count };
}
namespace coprocessor_field {
enum : std::uint8_t { status, lines, marks, capacity, longest, buffer_bytes, count };
}

inline constexpr FieldLayout kJobFields[] = {{"status", 0, FieldType::u8},
                                             {"shapes", 4, FieldType::u32},
                                             {"arena_asked", 8, FieldType::u32},
                                             {"arena_available", 12, FieldType::u32},
                                             {"job_capacity", 16, FieldType::u32}};
inline constexpr FieldLayout kMarkFields[] = {
    {"shape", 0, FieldType::u16}, {"pen", 2, FieldType::u16}, {"points", 4, FieldType::u32}};
inline constexpr FieldLayout kShapeDoneFields[] = {
    {"shape", 0, FieldType::u16},       {"status", 2, FieldType::u8},
    {"marks", 4, FieldType::u32},       {"points", 8, FieldType::u32},
    {"arena_used", 12, FieldType::u32}, {"arena_needed", 16, FieldType::u32}};
inline constexpr FieldLayout kEndFields[] = {
    {"status", 0, FieldType::u8},        {"static_bytes", 4, FieldType::u32},
    {"job_bytes", 8, FieldType::u32},    {"arena_used", 12, FieldType::u32},
    {"stack_bytes", 16, FieldType::u32}, {"ticks", 20, FieldType::u32},
    {"tick_hz", 24, FieldType::u32}};
inline constexpr FieldLayout kTrapFields[] = {{"code", 0, FieldType::u32}};
inline constexpr FieldLayout kCoprocessorFields[] = {
    {"status", 0, FieldType::u8},    {"lines", 4, FieldType::u32},
    {"marks", 8, FieldType::u32},    {"capacity", 12, FieldType::u32},
    {"longest", 16, FieldType::u32}, {"buffer_bytes", 20, FieldType::u32}};

template <std::size_t N>
constexpr FrameLayout layout(FrameType type, const char* what, std::uint8_t head,
                             const FieldLayout (&fields)[N], Tail tail) {
  return {type, what, head, fields, static_cast<std::uint8_t>(N), tail};
}

inline constexpr FrameLayout kFrames[] = {
    layout(FrameType::job, "job reply", 20, kJobFields, Tail::none),
    layout(FrameType::mark, "mark frame", 8, kMarkFields, Tail::points),
    layout(FrameType::shape_done, "shape-done frame", 20, kShapeDoneFields, Tail::none),
    layout(FrameType::end, "end frame", 28, kEndFields, Tail::none),
    layout(FrameType::trap, "trap frame", 4, kTrapFields, Tail::name),
    {FrameType::gcode, "G-code frame", 0, nullptr, 0, Tail::lines},
    layout(FrameType::coprocessor, "co-processor frame", 24, kCoprocessorFields, Tail::none),
};

constexpr std::size_t kMaxHeadBytes = 28;
constexpr std::size_t kMaxFields = 7;

// The layout of `type`, or nullptr for a type no frame has.
constexpr const FrameLayout* find_layout(FrameType type) {
  for (const FrameLayout& f : kFrames)
    if (f.type == type) return &f;
  return nullptr;
}

constexpr const FrameLayout& frame_layout(FrameType type) {
  return *find_layout(type);
}

// The table's own consistency: fields inside the head, in offset order, not overlapping,
// each aligned to its size; the index enums count the fields.
constexpr bool layout_ok(const FrameLayout& f) {
  if (f.head_bytes > kMaxHeadBytes || f.field_count > kMaxFields) return false;
  std::size_t end = 0;
  for (std::size_t i = 0; i < f.field_count; ++i) {
    const std::size_t n = field_bytes(f.fields[i].type);
    if (f.fields[i].offset < end || f.fields[i].offset % n != 0) return false;
    end = f.fields[i].offset + n;
  }
  return end <= f.head_bytes;
}
constexpr bool table_ok() {
  for (const FrameLayout& f : kFrames)
    if (!layout_ok(f) || find_layout(f.type) != &f) return false;
  return frame_layout(FrameType::job).field_count == job_field::count &&
         frame_layout(FrameType::mark).field_count == mark_field::count &&
         frame_layout(FrameType::shape_done).field_count == shape_done_field::count &&
         frame_layout(FrameType::end).field_count == end_field::count &&
         frame_layout(FrameType::trap).field_count == trap_field::count &&
         frame_layout(FrameType::coprocessor).field_count == coprocessor_field::count &&
         frame_layout(FrameType::mark).fields[mark_field::points].type == FieldType::u32;
}
static_assert(table_ok(), "the frame table contradicts itself");

// Hands the head of `f` (head_bytes, from values[field index]) to put(byte) in order; gaps
// become zeros. Byte by byte, so the firmware needs no buffer on its stack for it.
template <class Put>
void encode_head(const FrameLayout& f, const std::uint32_t* values, Put&& put) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < f.field_count; ++i) {
    for (; at < f.fields[i].offset; ++at) put(std::uint8_t{0});
    for (std::size_t k = 0; k < field_bytes(f.fields[i].type); ++k, ++at)
      put(static_cast<std::uint8_t>(values[i] >> (8 * k)));
  }
  for (; at < f.head_bytes; ++at) put(std::uint8_t{0});
}

// The same into out[0, head_bytes).
inline void encode_head(const FrameLayout& f, const std::uint32_t* values, std::uint8_t* out) {
  encode_head(f, values, [&out](std::uint8_t b) { *out++ = b; });
}

// Reads the head of `f` (the caller has checked it is there) into values[field index].
inline void decode_head(const FrameLayout& f, const std::uint8_t* p, std::uint32_t* values) {
  for (std::size_t i = 0; i < f.field_count; ++i) {
    const std::uint8_t* q = p + f.fields[i].offset;
    values[i] = f.fields[i].type == FieldType::u8    ? q[0]
                : f.fields[i].type == FieldType::u16 ? get_u16(q)
                                                     : get_u32(q);
  }
}

}  // namespace burin::core::wire
