// The reply frames' table (burin/core/wire_frames.hpp): frames encoded from it, as the firmware
// does, decode on the host into the same figures; a payload of the wrong size for its type is
// refused naming the byte offset; the sizes stay those docs/firmware.md documents.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

#include "burin/core/wire_decode.hpp"
#include "burin/core/wire_frames.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using namespace wire;

// One frame as the firmware writes it: header, head from the table, tail, CRC.
void append_frame(std::vector<std::uint8_t>& out, FrameType type,
                  std::initializer_list<std::uint32_t> values,
                  const std::vector<std::uint8_t>& tail = {}) {
  const FrameLayout& f = frame_layout(type);
  std::vector<std::uint8_t> body(5 + f.head_bytes);
  body[0] = static_cast<std::uint8_t>(type);
  put_u32(&body[1], static_cast<std::uint32_t>(f.head_bytes + tail.size()));
  std::vector<std::uint32_t> v(values);
  v.resize(kMaxFields);
  encode_head(f, v.data(), &body[5]);
  body.insert(body.end(), tail.begin(), tail.end());
  out.push_back(kSync);
  out.insert(out.end(), body.begin(), body.end());
  std::uint8_t crc[4];
  put_u32(crc, crc32_update(0, body.data(), body.size()));
  out.insert(out.end(), crc, crc + 4);
}

std::vector<std::uint8_t> f32_bytes(std::initializer_list<float> values) {
  std::vector<std::uint8_t> out;
  for (float x : values) {
    std::uint32_t u;
    std::memcpy(&u, &x, 4);
    std::uint8_t b[4];
    put_u32(b, u);
    out.insert(out.end(), b, b + 4);
  }
  return out;
}

TEST(WireFrames, EveryFrameTypeRoundTripsThroughTheTable) {
  std::vector<std::uint8_t> s;
  append_frame(s, FrameType::job, {0, 2, 1000, 3000, 4000});
  append_frame(s, FrameType::mark, {1, 3, 2}, f32_bytes({1.5f, 2.5f, 0.25f, 3.5f, 4.5f, 0.5f}));
  append_frame(s, FrameType::shape_done, {1, 0, 7, 99, 512, 640});
  const std::string gcode = "G0 X1 Y2\nM3 S90\n";
  append_frame(s, FrameType::gcode, {}, std::vector<std::uint8_t>(gcode.begin(), gcode.end()));
  append_frame(s, FrameType::coprocessor, {2, 11, 5, 256, 300, 8192});
  append_frame(s, FrameType::end, {4, 100, 200, 300, 400, 123456, 25000000});
  const McuRun run = decode_frames(s, {"first", "second"}, "reply.bin");
  EXPECT_EQ(run.job_status, JobStatus::ok);
  EXPECT_EQ(run.arena_available, 3000u);
  EXPECT_EQ(run.job_capacity, 4000u);
  ASSERT_EQ(run.marks.size(), 1u);
  EXPECT_EQ(run.marks[0].shape, "second");
  EXPECT_EQ(run.marks[0].pen, 3);
  ASSERT_EQ(run.marks[0].points.size(), 2u);
  EXPECT_FLOAT_EQ(float(run.marks[0].points[1].y), 4.5f);
  EXPECT_FLOAT_EQ(float(run.marks[0].points[1].width), 0.5f);
  ASSERT_EQ(run.shapes.size(), 1u);
  EXPECT_EQ(run.shapes[0].marks, 7u);
  EXPECT_EQ(run.shapes[0].points, 99u);
  EXPECT_EQ(run.shapes[0].arena_used, 512u);
  EXPECT_EQ(run.shapes[0].arena_needed, 640u);
  EXPECT_EQ(run.gcode, gcode);
  EXPECT_TRUE(run.coprocessor);
  EXPECT_EQ(run.gcode_status, GcodeStatus::line_too_long);
  EXPECT_EQ(run.gcode_lines, 11u);
  EXPECT_EQ(run.gcode_marks, 5u);
  EXPECT_EQ(run.gcode_capacity, 256u);
  EXPECT_EQ(run.gcode_longest, 300u);
  EXPECT_EQ(run.gcode_buffer_bytes, 8192u);
  EXPECT_TRUE(run.ended);
  EXPECT_EQ(run.status, FirmwareStatus::gcode_failed);
  EXPECT_EQ(run.static_bytes, 100u);
  EXPECT_EQ(run.job_bytes, 200u);
  EXPECT_EQ(run.arena_used, 300u);
  EXPECT_EQ(run.stack_bytes, 400u);
  EXPECT_EQ(run.ticks, 123456u);
  EXPECT_EQ(run.tick_hz, 25000000u);
}

TEST(WireFrames, TrapFrameCarriesItsName) {
  std::vector<std::uint8_t> s;
  append_frame(s, FrameType::trap, {1}, {'m', 'a', 'l', 'l', 'o', 'c', 0});
  append_frame(s, FrameType::end, {3});
  const McuRun run = decode_frames(s, {}, "reply.bin");
  EXPECT_EQ(run.trap, "malloc");
  EXPECT_EQ(run.status, FirmwareStatus::trapped);
}

// The sizes docs/firmware.md gives for the fixed frames.
TEST(WireFrames, FixedFrameSizesAreTheDocumentedOnes) {
  EXPECT_EQ(frame_layout(FrameType::job).head_bytes, 20);
  EXPECT_EQ(frame_layout(FrameType::shape_done).head_bytes, 20);
  EXPECT_EQ(frame_layout(FrameType::end).head_bytes, 28);
  EXPECT_EQ(frame_layout(FrameType::coprocessor).head_bytes, 24);
  EXPECT_EQ(frame_layout(FrameType::mark).head_bytes, 8);
}

std::string error_of(const std::vector<std::uint8_t>& s) {
  try {
    decode_frames(s, {"a"}, "reply.bin");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(WireFrames, WrongSizeForTheTypeIsRefusedAtItsOffset) {
  std::vector<std::uint8_t> s;
  append_frame(s, FrameType::job, {0, 1});
  const std::size_t second = s.size();
  append_frame(s, FrameType::end, {});
  // Cut the end frame's payload to 27 bytes and fix its length and CRC.
  s.erase(s.end() - 5);
  put_u32(&s[second + 2], 27);
  put_u32(&s[s.size() - 4], crc32_update(0, &s[second + 1], 5 + 27));
  const std::string e = error_of(s);
  EXPECT_NE(e.find("byte " + std::to_string(second)), std::string::npos) << e;
  EXPECT_NE(e.find("a 28-byte end frame"), std::string::npos) << e;
}

TEST(WireFrames, MarkWithTooFewPointBytesIsRefused) {
  std::vector<std::uint8_t> s;
  append_frame(s, FrameType::mark, {0, 1, 3}, f32_bytes({1, 2, 3, 4, 5, 6}));
  append_frame(s, FrameType::end, {});
  EXPECT_NE(error_of(s).find("a mark frame of 8 + 12 bytes per point"), std::string::npos)
      << error_of(s);
}

TEST(WireFrames, UnknownTypeNamesTheTableTypes) {
  std::vector<std::uint8_t> s;
  append_frame(s, FrameType::end, {});
  s[1] = 'Q';
  put_u32(&s[s.size() - 4], crc32_update(0, &s[1], 5 + 28));
  EXPECT_NE(error_of(s).find("a frame type J, M, S, E, T, G or C"), std::string::npos)
      << error_of(s);
}

}  // namespace
}  // namespace burin
