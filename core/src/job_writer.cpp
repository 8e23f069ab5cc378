// The job writer: the inverse of core/src/engine/job_reader.cpp, field for field.
#include "burin/core/job_writer.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "burin/core/arena_buffer.hpp"
#include "burin/core/engine.hpp"
#include "burin/core/job.hpp"
#include "burin/core/shape_view_host.hpp"

namespace burin::core {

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

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The smallest k <= 9 for which every value is exactly m / 10^k with m an i32 (the reader's
// division rounds as the scene parser rounded the decimal), or -1.
int exact_decimals(const double* v, std::size_t n, std::size_t stride) {
  double scale = 1;
  for (int k = 0; k <= kJobMaxDecimals; ++k, scale *= 10) {
    bool all = true;
    for (std::size_t i = 0; i < n && all; ++i) {
      const double m = std::nearbyint(v[i * stride] * scale);
      // What the reader computes, from the i32 it will see (-0.0 comes back as +0.0: refused).
      all = std::fabs(m) <= double(std::numeric_limits<std::int32_t>::max()) &&
            same_bits(double(static_cast<std::int32_t>(m)) / scale, v[i * stride]);
    }
    if (all) return k;
  }
  return -1;
}

std::uint64_t bits_of(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The grid's distinct doubles (by bits, so -0.0 stays itself) in order of first appearance,
// and each cell's index into them; empty when there are more than a palette holds.
struct Palette {
  std::vector<double> entries;
  std::vector<std::uint32_t> index;
};
Palette palette_of(const double* v, std::size_t n, std::size_t stride) {
  Palette p;
  std::map<std::uint64_t, std::uint32_t> seen;
  p.index.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto [it, added] = seen.emplace(bits_of(v[i * stride]), std::uint32_t(seen.size()));
    if (added) {
      if (p.entries.size() == kJobPalette16Max) return {};
      p.entries.push_back(v[i * stride]);
    }
    p.index.push_back(it->second);
  }
  return p;
}

std::size_t palette_bytes(const Palette& p, GridCoding coding) {
  const std::size_t per_cell = coding == GridCoding::palette8 ? 1 : 2;
  return 8 * p.entries.size() + (per_cell * p.index.size() + 7) / 8 * 8;
}

// One grid in its smallest exact coding: uniform, dec32, else a palette where that is smaller
// than f64 (only grids no decimal coding fits, so jobs of typed-in fields keep their bytes).
void put_grid(Out& out, const double* v, std::size_t n, std::size_t stride,
              std::uint8_t flags = 0) {
  bool uniform = n > 0;
  for (std::size_t i = 1; i < n && uniform; ++i) uniform = same_bits(v[i * stride], v[0]);
  const int k = uniform ? -1 : exact_decimals(v, n, stride);
  GridCoding coding = uniform ? GridCoding::uniform : k >= 0 ? GridCoding::dec32 : GridCoding::f64;
  Palette pal;
  if (coding == GridCoding::f64) {
    pal = palette_of(v, n, stride);
    const GridCoding narrowest =
        pal.entries.size() <= kJobPalette8Max ? GridCoding::palette8 : GridCoding::palette16;
    if (!pal.entries.empty() && palette_bytes(pal, narrowest) < 8 * n) coding = narrowest;
  }
  const bool palette = coding == GridCoding::palette8 || coding == GridCoding::palette16;
  out.put(static_cast<std::uint8_t>(coding));
  out.put(static_cast<std::uint8_t>(k >= 0 ? k : 0));
  out.put(flags);
  out.put(std::uint8_t{0});
  out.put(std::uint32_t(palette ? pal.entries.size() : 0));
  if (palette) {
    for (double e : pal.entries) out.put(e);
    for (std::uint32_t i : pal.index) {
      if (coding == GridCoding::palette8)
        out.put(static_cast<std::uint8_t>(i));
      else
        out.put(static_cast<std::uint16_t>(i));
    }
    out.pad8();
  } else if (coding == GridCoding::uniform) {
    out.put(v[0]);
  } else if (coding == GridCoding::dec32) {
    double scale = 1;
    for (int j = 0; j < k; ++j) scale *= 10;
    for (std::size_t i = 0; i < n; ++i)
      out.put(static_cast<std::int32_t>(std::nearbyint(v[i * stride] * scale)));
    out.pad8();
  } else {
    for (std::size_t i = 0; i < n; ++i) out.put(v[i * stride]);
  }
}

// Header byte 22: the extra grids any shape of the scene has.
std::uint8_t extra_grids(const Scene& scene) {
  std::uint8_t g = 0;
  for (const HatchingShape& s : scene.shapes) {
    if (!s.choppiness.values.empty()) g |= kJobGridChoppiness;
    if (!s.opacity.values.empty()) g |= kJobGridOpacity;
  }
  return g;
}

void put_extra_grid(Out& out, const ScalarGrid& g, double neutral) {
  if (g.values.empty())
    put_grid(out, &neutral, 1, 0);
  else
    put_grid(out, g.values.data(), g.values.size(), 1);
}

void put_shape(Out& out, const HatchingShape& s, double step, std::uint8_t grids) {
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
  // Barrier roles only where one differs from the paper's barrier (ordinary jobs unchanged).
  bool roles = false;
  for (const BarrierRole& r : s.barrier_roles) roles = roles || !r.ordinary();
  roles = roles && s.barrier_roles.size() == s.barriers.size();
  out.put(u32_of(roles ? s.barriers.size() : 0, s));
  for (double v : {s.bbox.x0, s.bbox.y0, s.bbox.x1, s.bbox.y1, step}) out.put(v);
  for (char c : s.name) out.put(c);
  out.put('\0');
  out.pad8();
  put_grid(out, s.width.values.data(), s.width.values.size(), 1,
           s.passes_follow_width ? kJobWidthPassesFollow : 0);
  put_grid(out, s.spacing.values.data(), s.spacing.values.size(), 1);
  const std::size_t n = s.direction.values.size();
  const Tensor* t = s.direction.values.data();
  for (double Tensor::*channel : {&Tensor::xx, &Tensor::xy, &Tensor::yy})
    put_grid(out, n > 0 ? &(t->*channel) : nullptr, n, 3);
  if (grids & kJobGridChoppiness) put_extra_grid(out, s.choppiness, 0.0);
  if (grids & kJobGridOpacity) put_extra_grid(out, s.opacity, 1.0);
  put_curves(out, s.mask, s);
  put_curves(out, s.barriers, s);
  if (roles)
    for (const BarrierRole& r : s.barrier_roles) {
      out.put(r.flags);
      for (int i = 1; i < 8; ++i) out.put(std::uint8_t{0});
      out.put(r.taper);
    }
  out.patch(start, u32_of(out.bytes.size() - start, s));
}

void put_gcode(Out& out, const JobGcode& g) {
  const std::size_t start = out.bytes.size();
  out.put(kJobGcodeMagic);
  out.put(kJobGcodeVersion);
  out.put(std::uint16_t{0});
  out.put(std::uint32_t{0});  // section bytes
  out.put(std::uint32_t{0});
  for (double v : {g.nib_width, g.draw_feed, g.travel_feed}) out.put(v);
  for (double v : g.place) out.put(v);
  out.put(g.width_scale);
  for (double v : g.machine) out.put(v);
  out.put(g.passes_option);
  for (std::uint32_t v : {g.decimals, g.rapid_travel, g.mark_points}) out.put(v);
  const char* texts[] = {g.start, g.pen_down, g.pen_up, g.end};
  for (const char* t : texts) {
    const std::size_t n = std::strlen(t) + 1;
    if (n > kJobMaxGcodeText)
      throw std::runtime_error("G-code section: a profile text is over " +
                               std::to_string(kJobMaxGcodeText) + " bytes");
    out.put(static_cast<std::uint32_t>(n));
  }
  for (const char* t : texts) {
    for (const char* c = t; *c; ++c) out.put(*c);
    out.put('\0');
    out.pad8();
  }
  out.patch(start + 8, static_cast<std::uint32_t>(out.bytes.size() - start));
}
void seal(Out& out) {  // the CRC over everything but itself
  std::uint32_t crc = crc32_update(0, out.bytes.data(), 28);
  crc = crc32_update(crc, out.bytes.data() + kJobHeaderBytes, out.bytes.size() - kJobHeaderBytes);
  out.patch(28, crc);
}

// The sizes a receiver needs for each shape of the job in `out` (records written, header
// complete but for the CRC): each shape hatched here exactly as the firmware will hatch it,
// from the job's own records, under the shape's bounds; its high-water marks become its caps.
// Patches the arena bytes to the largest arena those caps carve.
void put_sizes(Out& out, const Scene& scene, const HatchOptions& options) {
  JobHeader h;
  const JobStatus st = check_job(out.bytes.data(), out.bytes.size(), h);
  if (st != JobStatus::ok)
    throw std::runtime_error(std::string("job not packable: ") + describe(st));
  const std::size_t start = out.bytes.size();
  out.put(kJobSizesMagic);
  out.put(kJobSizesVersion);
  out.put(std::uint16_t{0});
  out.put(std::uint32_t{0});  // section bytes
  out.put(static_cast<std::uint32_t>(scene.shapes.size()));
  // The records are read from a copy: `out` grows below.
  const std::vector<std::uint8_t> job(out.bytes.begin(), out.bytes.begin() + long(start));
  JobShapes shapes(job.data(), h);
  ShapeView view;
  std::size_t arena = 0;
  for (const HatchingShape& s : scene.shapes) {
    if (!shapes.next(view)) throw std::runtime_error("job not packable: record unreadable");
    EngineOptions eo;  // what the firmware sets
    eo.seeding = options.seeding;
    ArenaBuffer buffer(u32_of(engine_bytes_needed(view, eo), s));
    const EngineRun run = run_engine(view, eo, buffer.data(), buffer.size(), MarkSink{});
    if (run.status != EngineStatus::ok)
      throw std::runtime_error("shape \"" + s.name + "\": " + describe(run.status));
    eo.sizes = measured_sizes(run);
    arena = std::max(arena, engine_bytes_needed(view, eo));
    for (std::size_t v : {eo.sizes.points, eo.sizes.runs, eo.sizes.neighbours, eo.sizes.secondary,
                          eo.sizes.line_below, eo.sizes.line_above, eo.sizes.barrier_entries,
                          eo.sizes.field_entries, eo.sizes.mask_entries, std::size_t{0}})
      out.put(u32_of(v, s));
  }
  out.patch(start + 8, static_cast<std::uint32_t>(out.bytes.size() - start));
  out.patch(16, u32_of(arena, HatchingShape{}));
}
}  // namespace

std::vector<std::uint8_t> pack_job(const Scene& scene, const HatchOptions& options,
                                   const JobGcode* gcode) {
  Out out;
  out.put(kJobMagic);
  out.put(kJobVersion);
  out.put(static_cast<std::uint16_t>(kJobHeaderBytes));
  out.put(std::uint32_t{0});  // total bytes
  out.put(static_cast<std::uint32_t>(scene.shapes.size()));
  out.put(std::uint32_t{0});  // arena bytes
  out.put(static_cast<std::uint8_t>(options.seeding));
  out.put(gcode ? kJobSectionGcode : std::uint8_t{0});  // the sizes bit comes with its section
  const std::uint8_t grids = extra_grids(scene);
  out.put(grids);
  for (int i = 0; i < 5; ++i) out.put(std::uint8_t{0});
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
    put_shape(out, s, engine_step(s, eo), grids);
  }
  if (gcode) put_gcode(out, *gcode);
  const HatchingShape none;
  out.patch(8, u32_of(out.bytes.size(), none));
  out.patch(16, u32_of(arena, none));
  seal(out);
  put_sizes(out, scene, options);
  out.patch(8, u32_of(out.bytes.size(), none));
  out.patch(21, static_cast<std::uint8_t>(out.bytes[21] | kJobSectionSizes));
  seal(out);
  // The reader's limits (finite values, curves near the bbox) hold for every loaded scene; a
  // job that breaks them is refused here, where the message can still name the scene.
  JobHeader h;
  const JobStatus st = check_job(out.bytes.data(), out.bytes.size(), h);
  if (st != JobStatus::ok)
    throw std::runtime_error(std::string("job not packable: ") + describe(st));
  return out.bytes;
}

}  // namespace burin::core
