// Decoding the firmware's reply frames (burin/core/wire.hpp) on the host.
#include "burin/core/wire_decode.hpp"

#include <cstring>

#include "burin/base/error.hpp"

namespace burin {

namespace {
using wire::get_u16;
using wire::get_u32;

float f32_at(const std::uint8_t* p) {
  const std::uint32_t u = get_u32(p);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

std::string at(std::size_t offset) {
  return "byte " + std::to_string(offset);
}

void need(bool ok, const std::string& source, std::size_t offset, const std::string& what) {
  if (!ok) throw InputError(source, at(offset), what);
}

void decode_mark(const std::uint8_t* p, std::size_t n, const std::vector<std::string>& names,
                 McuRun& run, const std::string& source, std::size_t offset) {
  need(n >= 8, source, offset, "a mark frame of at least 8 payload bytes");
  const std::uint16_t shape = get_u16(p);
  const std::uint32_t count = get_u32(p + 4);
  need(n == 8 + std::uint64_t(count) * wire::kPointBytes, source, offset,
       "a mark frame of 8 + 12 bytes per point");
  need(shape < names.size(), source, offset, "a shape index the job has");
  Mark m;
  m.shape = names[shape];
  m.shape_index = shape;
  m.pen = get_u16(p + 2);
  m.points.resize(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::uint8_t* q = p + 8 + std::size_t(i) * wire::kPointBytes;
    m.points[i] = {f32_at(q), f32_at(q + 4), f32_at(q + 8)};
  }
  run.marks.push_back(std::move(m));
}

void decode_payload(wire::FrameType type, const std::uint8_t* p, std::size_t n,
                    const std::vector<std::string>& names, McuRun& run, const std::string& source,
                    std::size_t offset) {
  switch (type) {
    case wire::FrameType::job:
      need(n == 20, source, offset, "a 20-byte job reply");
      run.job_status = static_cast<JobStatus>(p[0]);
      run.arena_available = get_u32(p + 12);
      run.job_capacity = get_u32(p + 16);
      return;
    case wire::FrameType::mark:
      decode_mark(p, n, names, run, source, offset);
      return;
    case wire::FrameType::shape_done: {
      need(n == 20, source, offset, "a 20-byte shape-done frame");
      McuShapeResult s;
      s.status = static_cast<EngineStatus>(p[2]);
      s.marks = get_u32(p + 4);
      s.points = get_u32(p + 8);
      s.arena_used = get_u32(p + 12);
      s.arena_needed = get_u32(p + 16);
      run.shapes.push_back(s);
      return;
    }
    case wire::FrameType::end:
      need(n == 28, source, offset, "a 28-byte end frame");
      run.ended = true;
      run.status = static_cast<wire::FirmwareStatus>(p[0]);
      run.static_bytes = get_u32(p + 4);
      run.job_bytes = get_u32(p + 8);
      run.arena_used = get_u32(p + 12);
      run.stack_bytes = get_u32(p + 16);
      run.ticks = get_u32(p + 20);
      run.tick_hz = get_u32(p + 24);
      return;
    case wire::FrameType::trap:
      need(n > 4 && p[n - 1] == 0, source, offset, "a trap frame with a NUL-terminated name");
      run.trap = reinterpret_cast<const char*>(p + 4);
      return;
    case wire::FrameType::gcode:
      need(n > 0 && p[n - 1] == '\n', source, offset, "a G-code frame of whole lines");
      run.gcode.append(reinterpret_cast<const char*>(p), n);
      return;
    case wire::FrameType::coprocessor:
      need(n == 24, source, offset, "a 24-byte co-processor frame");
      run.coprocessor = true;
      run.gcode_status = static_cast<wire::GcodeStatus>(p[0]);
      run.gcode_lines = get_u32(p + 4);
      run.gcode_marks = get_u32(p + 8);
      run.gcode_capacity = get_u32(p + 12);
      run.gcode_longest = get_u32(p + 16);
      run.gcode_buffer_bytes = get_u32(p + 20);
      return;
  }
  need(false, source, offset, "a frame type J, M, S, E, T, G or C");
}
}  // namespace

McuRun decode_frames(const std::vector<std::uint8_t>& bytes, const std::vector<std::string>& names,
                     const std::string& source) {
  McuRun run;
  std::size_t i = 0;
  while (i < bytes.size() && !run.ended) {
    need(bytes[i] == wire::kSync, source, i, "frame sync byte 0xA5");
    need(bytes.size() - i >= wire::kFrameOverhead, source, i, "a whole frame header");
    const std::uint32_t n = get_u32(&bytes[i + 2]);
    need(bytes.size() - i - wire::kFrameOverhead >= n, source, i,
         "a frame as long as its length field says");
    const std::uint8_t* body = &bytes[i + 1];
    const std::uint32_t crc = crc32_update(0, body, 5 + std::size_t(n));
    need(crc == get_u32(body + 5 + n), source, i, "a frame whose CRC-32 matches");
    decode_payload(static_cast<wire::FrameType>(body[0]), body + 5, n, names, run, source, i);
    i += wire::kFrameOverhead + n;
  }
  need(run.ended, source, i, "an end frame ('E'): the firmware stopped before finishing");
  return run;
}

std::vector<std::string> job_shape_names(const std::vector<std::uint8_t>& job,
                                         const std::string& source) {
  // check_job needs an 8-aligned buffer; a vector of doubles is one.
  std::vector<double> aligned((job.size() + 7) / 8);
  std::memcpy(aligned.data(), job.data(), job.size());
  const auto* b = reinterpret_cast<const std::uint8_t*>(aligned.data());
  JobHeader h;
  const JobStatus st = check_job(b, job.size(), h);
  if (st != JobStatus::ok) throw InputError(source, "", describe(st));
  std::vector<std::string> names;
  JobShapes shapes(b, h);
  ShapeView v;
  while (shapes.next(v)) names.emplace_back(v.name);
  return names;
}

}  // namespace burin
