// The job writer: the inverse of core/src/engine/job_reader.cpp, field for field.
#include "burin/core/job_writer.hpp"

#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "burin/core/engine.hpp"
#include "burin/core/job.hpp"

namespace burin {

namespace {
class Out {
 public:
  std::vector<std::uint8_t> bytes;
  template <class T>
  void put(T v) {
    const std::size_t at = bytes.size();
    bytes.resize(at + sizeof v);
    std::memcpy(bytes.data() + at, &v, sizeof v);
  }
  void pad8() { bytes.resize((bytes.size() + 7) / 8 * 8, 0); }
  template <class T>
  void patch(std::size_t at, T v) {
    std::memcpy(bytes.data() + at, &v, sizeof v);
  }
};

std::uint32_t u32_of(std::size_t n, const HatchingShape& s) {
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("shape \"" + s.name + "\" is too large for the job format");
  return static_cast<std::uint32_t>(n);
}

std::size_t point_count(const std::vector<Polyline>& curves) {
  std::size_t n = 0;
  for (const Polyline& c : curves) n += c.size();
  return n;
}

void put_curves(Out& out, const std::vector<Polyline>& curves, const HatchingShape& s) {
  std::size_t end = 0;
  for (const Polyline& c : curves) out.put(u32_of(end += c.size(), s));
  out.pad8();
  for (const Polyline& c : curves)
    for (Vec2 p : c) {
      out.put(p.x);
      out.put(p.y);
    }
}

void put_shape(Out& out, const HatchingShape& s, double step) {
  const std::size_t start = out.bytes.size();
  const std::size_t name_bytes = (s.name.size() + 1 + 7) / 8 * 8;
  out.put(std::uint32_t{0});  // record bytes, patched below
  out.put(u32_of(name_bytes, s));
  out.put(std::int32_t{s.pen});
  out.put(std::int32_t{s.cols});
  out.put(std::int32_t{s.rows});
  out.put(u32_of(s.mask.size(), s));
  out.put(u32_of(point_count(s.mask), s));
  out.put(u32_of(s.barriers.size(), s));
  out.put(u32_of(point_count(s.barriers), s));
  out.put(std::uint32_t{0});
  for (double v : {s.bbox.x0, s.bbox.y0, s.bbox.x1, s.bbox.y1, step}) out.put(v);
  for (char c : s.name) out.put(c);
  out.put('\0');
  out.pad8();
  for (double v : s.width.values) out.put(v);
  for (double v : s.spacing.values) out.put(v);
  for (const Tensor& t : s.direction.values) {
    out.put(t.xx);
    out.put(t.xy);
    out.put(t.yy);
  }
  put_curves(out, s.mask, s);
  put_curves(out, s.barriers, s);
  out.patch(start, u32_of(out.bytes.size() - start, s));
}
}  // namespace

std::vector<std::uint8_t> pack_job(const Scene& scene, const HatchOptions& options) {
  Out out;
  out.put(kJobMagic);
  out.put(kJobVersion);
  out.put(static_cast<std::uint16_t>(kJobHeaderBytes));
  out.put(std::uint32_t{0});  // total bytes
  out.put(static_cast<std::uint32_t>(scene.shapes.size()));
  out.put(std::uint32_t{0});  // arena bytes
  out.put(static_cast<std::uint8_t>(options.seeding));
  for (int i = 0; i < 7; ++i) out.put(std::uint8_t{0});
  out.put(std::uint32_t{0});  // CRC
  std::size_t arena = 0;
  for (const HatchingShape& s : scene.shapes) {
    EngineOptions eo;
    eo.seeding = options.seeding;
    eo.step = options.step;
    const std::size_t bytes = engine_bytes_needed(s, eo);
    if (bytes == 0)
      throw std::runtime_error("shape \"" + s.name +
                               "\": " + describe(EngineStatus::invalid_shape));
    arena = std::max(arena, bytes);
    // The resolved step, so that the receiver needs no options to hatch the same marks.
    put_shape(out, s, engine_step(s, eo));
  }
  const HatchingShape none;
  out.patch(8, u32_of(out.bytes.size(), none));
  out.patch(16, u32_of(arena, none));
  std::uint32_t crc = crc32_update(0, out.bytes.data(), 28);
  crc = crc32_update(crc, out.bytes.data() + kJobHeaderBytes, out.bytes.size() - kJobHeaderBytes);
  out.patch(28, crc);
  // The reader's limits (finite values, curves near the bbox) hold for every loaded scene; a
  // job that breaks them is refused here, where the message can still name the scene.
  JobHeader h;
  const JobStatus st = check_job(out.bytes.data(), out.bytes.size(), h);
  if (st != JobStatus::ok)
    throw std::runtime_error(std::string("job not packable: ") + describe(st));
  return out.bytes;
}

}  // namespace burin
