// The firmware's reply stream on its UART: framed, little-endian, each frame checked by CRC-32
// (burin/core/job.hpp), so the host can tell a damaged line from a wrong result.
//
//   frame: u8 sync 0xA5, u8 type, u32 payload bytes, payload, u32 CRC-32 of type..payload end
// Each type's payload (the fields, their offsets and sizes, what follows them) is the frame
// table in burin/core/wire_frames.hpp, which both the firmware's encoder and the host's
// decoder use. In short: 'J' job accepted or refused, 'M' mark (points of f32 x, y, width),
// 'S' shape done, 'E' end of job (memory and run-time figures, docs/firmware.md), 'T' trap
// (code 1 heap use, 2 hard fault, then the name of the call), 'G' whole GRBL lines, 'C'
// co-processor done (before 'E').
#pragma once
#include <cstddef>
#include <cstdint>

namespace burin::core::wire {

constexpr std::uint8_t kSync = 0xa5;
constexpr std::size_t kFrameOverhead = 10;  // sync, type, length, CRC
constexpr std::size_t kPointBytes = 12;     // f32 x, y, width

enum class FrameType : std::uint8_t {
  job = 'J',
  mark = 'M',
  shape_done = 'S',
  end = 'E',
  trap = 'T',
  gcode = 'G',
  coprocessor = 'C',
};

// How the firmware ended a job; stable numbers, described by describe(FirmwareStatus).
enum class FirmwareStatus : std::uint8_t {
  ok = 0,
  job_refused = 1,    // the 'J' frame's JobStatus says why
  engine_failed = 2,  // a shape ended with an EngineStatus other than ok ('S' says which)
  trapped = 3,        // heap use or a fault ('T' frame)
  gcode_failed = 4,   // the G-code co-processor stopped ('C' frame's GcodeStatus says why)
};

const char* describe(FirmwareStatus status);

// How the G-code co-processor ended; stable numbers, described by describe(GcodeStatus).
enum class GcodeStatus : std::uint8_t {
  ok = 0,
  mark_too_long = 1,  // a mark has more points than the job's pass buffers hold (mark_points)
  line_too_long = 2,  // a line would exceed GRBL's line buffer (kGcodeMaxLine)
  no_room = 3,        // the pass buffers do not fit beside the engine's arena
};

const char* describe(GcodeStatus status);
// Characters of one G-code line: GRBL's 80-byte line buffer less the newline. The host writer's
// limit is machine::kGrblMaxLineChars; gcode_writer.cpp asserts the two agree.
constexpr std::size_t kGcodeMaxLine = 79;

// Little-endian stores for frame payloads.
inline void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline std::uint16_t get_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t get_u32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

}  // namespace burin::core::wire
