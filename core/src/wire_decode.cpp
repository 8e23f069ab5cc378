// Decoding the firmware's reply frames (burin/core/wire.hpp) on the host.
#include "burin/core/wire_decode.hpp"

#include <cstring>
#include <iterator>

#include "burin/base/error.hpp"
#include "burin/core/wire_frames.hpp"

namespace burin::core {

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

// The payload's size against the frame table: a head and the tail the type has.
void check_size(const wire::FrameLayout& f, const std::uint8_t* p, std::size_t n,
                const std::string& source, std::size_t offset) {
  const std::string head = std::to_string(f.head_bytes);
  switch (f.tail) {
    case wire::Tail::none:
      need(n == f.head_bytes, source, offset, "a " + head + "-byte " + f.what);
      return;
    case wire::Tail::points: {
      need(n >= f.head_bytes, source, offset,
           std::string("a ") + f.what + " of at least " + head + " payload bytes");
      const std::uint32_t count = get_u32(p + f.fields[wire::mark_field::points].offset);
      need(n == f.head_bytes + std::uint64_t(count) * wire::kPointBytes, source, offset,
           std::string("a ") + f.what + " of " + head + " + " + std::to_string(wire::kPointBytes) +
               " bytes per point");
      return;
    }
    case wire::Tail::name:
      need(n > f.head_bytes && p[n - 1] == 0, source, offset,
           std::string("a ") + f.what + " with a NUL-terminated name");
      return;
    case wire::Tail::lines:
      need(n > f.head_bytes && p[n - 1] == '\n', source, offset,
           std::string("a ") + f.what + " of whole lines");
      return;
  }
}

std::string type_letters() {
  std::string s;
  for (std::size_t i = 0; i < std::size(wire::kFrames); ++i) {
    if (i > 0) s += i + 1 == std::size(wire::kFrames) ? " or " : ", ";
    s += static_cast<char>(wire::kFrames[i].type);
  }
  return s;
}

// What a mark takes from its shape in the job.
struct JobNames {
  const std::vector<std::string>& names;
  const std::vector<bool>& follow_width;
};

void decode_mark(const std::uint8_t* p, const std::uint32_t* v, const JobNames& job, McuRun& run,
                 const std::string& source, std::size_t offset) {
  using namespace wire::mark_field;
  need(v[shape] < job.names.size(), source, offset, "a shape index the job has");
  Mark m;
  m.shape = job.names[v[shape]];
  m.passes_follow_width = v[shape] < job.follow_width.size() && job.follow_width[v[shape]];
  m.shape_index = static_cast<int>(v[shape]);
  m.pen = static_cast<int>(v[pen]);
  m.points.resize(v[points]);
  const std::uint8_t* q = p + wire::frame_layout(wire::FrameType::mark).head_bytes;
  for (std::uint32_t i = 0; i < v[points]; ++i, q += wire::kPointBytes)
    m.points[i] = {f32_at(q), f32_at(q + 4), f32_at(q + 8)};
  run.marks.push_back(std::move(m));
}

void decode_payload(wire::FrameType type, const std::uint8_t* p, std::size_t n,
                    const JobNames& names, McuRun& run, const std::string& source,
                    std::size_t offset) {
  const wire::FrameLayout* f = wire::find_layout(type);
  need(f != nullptr, source, offset, "a frame type " + type_letters());
  check_size(*f, p, n, source, offset);
  std::uint32_t v[wire::kMaxFields];
  wire::decode_head(*f, p, v);
  switch (type) {
    case wire::FrameType::job: {
      using namespace wire::job_field;
      run.job_status = static_cast<JobStatus>(v[status]);
      run.arena_available = v[arena_available];
      run.job_capacity = v[job_capacity];
      return;
    }
    case wire::FrameType::mark:
      decode_mark(p, v, names, run, source, offset);
      return;
    case wire::FrameType::shape_done: {
      using namespace wire::shape_done_field;
      McuShapeResult s;
      s.status = static_cast<EngineStatus>(v[status]);
      s.marks = v[marks];
      s.points = v[points];
      s.arena_used = v[arena_used];
      s.arena_needed = v[arena_needed];
      run.shapes.push_back(s);
      return;
    }
    case wire::FrameType::end: {
      using namespace wire::end_field;
      run.ended = true;
      run.status = static_cast<wire::FirmwareStatus>(v[status]);
      run.static_bytes = v[static_bytes];
      run.job_bytes = v[job_bytes];
      run.arena_used = v[arena_used];
      run.stack_bytes = v[stack_bytes];
      run.ticks = v[ticks];
      run.tick_hz = v[tick_hz];
      return;
    }
    case wire::FrameType::trap:
      run.trap = reinterpret_cast<const char*>(p + f->head_bytes);
      return;
    case wire::FrameType::gcode:
      run.gcode.append(reinterpret_cast<const char*>(p), n);
      return;
    case wire::FrameType::coprocessor: {
      using namespace wire::coprocessor_field;
      run.coprocessor = true;
      run.gcode_status = static_cast<wire::GcodeStatus>(v[status]);
      run.gcode_lines = v[lines];
      run.gcode_marks = v[marks];
      run.gcode_capacity = v[capacity];
      run.gcode_longest = v[longest];
      run.gcode_buffer_bytes = v[buffer_bytes];
      return;
    }
  }
}
}  // namespace

McuRun decode_frames(const std::vector<std::uint8_t>& bytes, const std::vector<std::string>& names,
                     const std::string& source, const std::vector<bool>& shapes_follow_width) {
  const JobNames job{names, shapes_follow_width};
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
    decode_payload(static_cast<wire::FrameType>(body[0]), body + 5, n, job, run, source, i);
    i += wire::kFrameOverhead + n;
  }
  need(run.ended, source, i, "an end frame ('E'): the firmware stopped before finishing");
  return run;
}

namespace {
// Calls each(ShapeView) for every shape of a job check_job() accepts; throws InputError
// naming `source` otherwise.
template <class Each>
void each_job_shape(const std::vector<std::uint8_t>& job, const std::string& source, Each each) {
  // check_job needs an 8-aligned buffer; a vector of doubles is one.
  std::vector<double> aligned((job.size() + 7) / 8);
  std::memcpy(aligned.data(), job.data(), job.size());
  const auto* b = reinterpret_cast<const std::uint8_t*>(aligned.data());
  JobHeader h;
  const JobStatus st = check_job(b, job.size(), h);
  if (st != JobStatus::ok) throw InputError(source, "", describe(st));
  JobShapes shapes(b, h);
  ShapeView v;
  while (shapes.next(v)) each(v);
}
}  // namespace

std::vector<std::string> job_shape_names(const std::vector<std::uint8_t>& job,
                                         const std::string& source) {
  std::vector<std::string> names;
  each_job_shape(job, source, [&](const ShapeView& v) { names.emplace_back(v.name); });
  return names;
}

std::vector<bool> job_shapes_follow_width(const std::vector<std::uint8_t>& job,
                                          const std::string& source) {
  std::vector<bool> follow;
  each_job_shape(job, source, [&](const ShapeView& v) { follow.push_back(v.passes_follow_width); });
  return follow;
}

}  // namespace burin::core
