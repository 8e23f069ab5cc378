// A tone shape's HatchingShape::passes_follow_width through the job (burin/core/job.hpp, bit 0
// of the width grid's header byte 2): the reader gives it back, the host's decode of the
// firmware's reply gives it to the marks, and a job without a tone shape keeps its bytes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "aligned_job.hpp"
#include "burin/core/job.hpp"
#include "burin/core/job_writer.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/core/wire.hpp"
#include "burin/core/wire_decode.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

const char* const kPlain =
    R"({"burin":1,"canvas":{"width":100,"height":100},"shapes":[{"name":"p","mask":[[[10,10],[60,10],[60,60],[10,60]]],"width":0.6,"spacing":2,"direction":30}]})";
const char* const kTwoShapes =
    R"({"burin":1,"canvas":{"width":100,"height":100},"shapes":[{"name":"p","mask":[[[10,10],[60,10],[60,60],[10,60]]],"width":0.6,"spacing":2,"direction":30},{"name":"t","mask":[[[10,10],[60,10],[60,60],[10,60]]],"width":0.6,"spacing":2,"direction":30,"ops":[{"op":"tone","value":0.6}]}]})";

// Offset of the first shape's width grid (a one-character name takes 8 bytes).
constexpr std::size_t kWidthGrid = kJobHeaderBytes + kJobRecordHeaderBytes + 8;

std::vector<bool> flags_of(const std::vector<std::uint8_t>& bytes) {
  Aligned job(bytes);
  JobHeader h;
  EXPECT_EQ(check_job(job.data(), job.size, h), JobStatus::ok);
  std::vector<bool> out;
  JobShapes shapes(job.data(), h);
  ShapeView v;
  while (shapes.next(v)) out.push_back(v.passes_follow_width);
  return out;
}

// The plain shape, then the tone shape's layers (docs/tone.md: one shape per layer).
TEST(JobFollowWidth, ReaderGivesEachShapeItsFlag) {
  const Scene scene = parse_scene_json(kTwoShapes, "t.json");
  ASSERT_GE(scene.shapes.size(), 2u);
  std::vector<bool> want;
  for (const HatchingShape& s : scene.shapes) want.push_back(s.passes_follow_width);
  EXPECT_FALSE(want.front());
  EXPECT_TRUE(want.back());
  const std::vector<std::uint8_t> bytes = pack_job(scene, {});
  EXPECT_EQ(flags_of(bytes), want);
  EXPECT_EQ(job_shapes_follow_width(bytes, "job.bin"), want);
}

TEST(JobFollowWidth, FlagTakesNoBytesAndOnlyTheWidthGridMayHoldIt) {
  Scene scene = parse_scene_json(kPlain, "p.json");
  const std::vector<std::uint8_t> plain = pack_job(scene, {});
  scene.shapes[0].passes_follow_width = true;
  const std::vector<std::uint8_t> flagged = pack_job(scene, {});
  ASSERT_EQ(flagged.size(), plain.size());
  // The bytes differ in the flag and the CRC only.
  std::vector<std::size_t> differ;
  for (std::size_t i = 0; i < plain.size(); ++i)
    if (plain[i] != flagged[i] && (i < 28 || i >= 32)) differ.push_back(i);
  EXPECT_EQ(differ, (std::vector<std::size_t>{kWidthGrid + 2}));
  EXPECT_EQ(flags_of(flagged), (std::vector<bool>{true}));
  // Another bit of the byte, or the bit on the spacing grid (uniform: 16 bytes on), is refused.
  auto status_with = [&](std::size_t at, std::uint8_t v) {
    std::vector<std::uint8_t> b = plain;
    b[at] = v;
    recrc(b);
    Aligned job(b);
    JobHeader h;
    return check_job(job.data(), job.size, h);
  };
  ASSERT_EQ(plain[kWidthGrid], std::uint8_t(GridCoding::uniform));
  EXPECT_EQ(status_with(kWidthGrid + 2, 2), JobStatus::bad_record);
  EXPECT_EQ(status_with(kWidthGrid + 16 + 2, kJobWidthPassesFollow), JobStatus::bad_record);
}

TEST(JobFollowWidth, DecodedMarksTakeTheirShapesFlag) {
  // Two one-point mark frames, of shape 1 then shape 0, and the end frame.
  std::vector<std::uint8_t> s;
  auto frame = [&](wire::FrameType type, std::vector<std::uint8_t> payload) {
    std::vector<std::uint8_t> body{static_cast<std::uint8_t>(type), 0, 0, 0, 0};
    wire::put_u32(&body[1], static_cast<std::uint32_t>(payload.size()));
    body.insert(body.end(), payload.begin(), payload.end());
    s.push_back(wire::kSync);
    s.insert(s.end(), body.begin(), body.end());
    std::uint8_t crc[4];
    wire::put_u32(crc, crc32_update(0, body.data(), body.size()));
    s.insert(s.end(), crc, crc + 4);
  };
  for (std::uint8_t shape : {std::uint8_t{1}, std::uint8_t{0}}) {
    std::vector<std::uint8_t> p(8 + wire::kPointBytes, 0);
    p[0] = shape, p[2] = 1, p[4] = 1;  // shape, pen 1, one point at (0, 0), width 0
    frame(wire::FrameType::mark, p);
  }
  frame(wire::FrameType::end, std::vector<std::uint8_t>(28, 0));
  const McuRun run = decode_frames(s, {"p", "t"}, "reply.bin", {false, true});
  ASSERT_EQ(run.marks.size(), 2u);
  EXPECT_TRUE(run.marks[0].passes_follow_width);
  EXPECT_FALSE(run.marks[1].passes_follow_width);
  // Without the job's flags (older callers), no mark follows the width.
  EXPECT_FALSE(decode_frames(s, {"p", "t"}, "reply.bin").marks[0].passes_follow_width);
}

}  // namespace
}  // namespace burin
