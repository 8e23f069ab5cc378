// The job reader, shared by the host and the firmware: bounds-checked, allocation-free, and it
// never trusts a count before checking it against the bytes that are really there.
#include <cmath>
#include <cstring>

#include "burin/core/job.hpp"

namespace burin::core {

namespace {
constexpr const char* kDescriptions[] = {
    "ok",
    "job truncated: shorter than its header or the length it declares",
    "not a burin job (magic \"BJOB\" missing)",
    "unknown job format version",
    "job length inconsistent (not a multiple of 8, or records do not fill it)",
    "job CRC-32 mismatch (damaged in transit)",
    "inconsistent shape record (counts, sizes or name)",
    "job buffer not 8-byte aligned",
    "job or its arena larger than the receiver has room for",
    "seeding method out of range",
    "a value not finite, a grid over 4e6 cells, or a curve point far outside the bbox",
};

std::uint32_t u32_at(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
std::uint16_t u16_at(const std::uint8_t* p) {
  std::uint16_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
std::int32_t i32_at(const std::uint8_t* p) {
  std::int32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
double f64_at(const std::uint8_t* p) {
  double v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
constexpr std::uint64_t pad8(std::uint64_t n) {
  return (n + 7) / 8 * 8;
}

// Bytes of curve data for `curves` ends and `points` points (both padded to 8).
std::uint64_t curve_bytes(std::uint64_t curves, std::uint64_t points) {
  return pad8(4 * curves) + 16 * points;
}

// Checks that curves' ends are non-decreasing and end at `points`; ends are 8-aligned.
bool ends_ok(const std::uint8_t* p, std::uint32_t curves, std::uint32_t points) {
  std::uint32_t prev = 0;
  for (std::uint32_t i = 0; i < curves; ++i) {
    const std::uint32_t e = u32_at(p + 4 * std::size_t(i));
    if (e < prev || e > points) return false;
    prev = e;
  }
  return prev == points;  // no curves: points must be 0 too
}

bool finite(double v) {
  return v - v == 0;  // false for inf and NaN; no <cmath> classification needed
}

bool all_finite(const std::uint8_t* p, std::uint64_t doubles) {
  for (std::uint64_t i = 0; i < doubles; ++i)
    if (!finite(f64_at(p + 8 * i))) return false;
  return true;
}

// Every point finite and within the bbox grown by kJobCurveReach of its size on each side.
bool points_near(const std::uint8_t* p, std::uint32_t n, const BBox& box) {
  const double gx = kJobCurveReach * box.width(), gy = kJobCurveReach * box.height();
  for (std::uint32_t i = 0; i < n; ++i) {
    const double x = f64_at(p + 16 * std::size_t(i)), y = f64_at(p + 16 * std::size_t(i) + 8);
    if (!(x >= box.x0 - gx && x <= box.x1 + gx && y >= box.y0 - gy && y <= box.y1 + gy))
      return false;
  }
  return true;
}

enum class Parse { ok, bad_record, bad_value };

constexpr double kPow10[kJobMaxDecimals + 1] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

// Reads the grid at p (at most `room` bytes) into g; `size` gets its bytes.
// Byte 2 may hold the bits in `flags_allowed` (the width grid's kJobWidthPassesFollow).
Parse parse_grid(const std::uint8_t* p, std::uint64_t room, std::uint64_t cells, GridValues& g,
                 std::uint64_t& size, std::uint8_t flags_allowed) {
  if (room < kJobGridHeaderBytes) return Parse::bad_record;
  const auto coding = static_cast<GridCoding>(p[0]);
  const bool palette = coding == GridCoding::palette8 || coding == GridCoding::palette16;
  if ((p[2] & ~flags_allowed) != 0) return Parse::bad_record;
  // Bytes 4..7 are the palette's entry count in the palette codings, zero in the others.
  for (std::size_t i = 3; i < (palette ? 4 : kJobGridHeaderBytes); ++i)
    if (p[i] != 0) return Parse::bad_record;
  const std::uint8_t* values = p + kJobGridHeaderBytes;
  g = GridValues{};
  g.count = std::size_t(cells);
  switch (coding) {
    case GridCoding::f64:
      size = kJobGridHeaderBytes + 8 * cells;
      if (p[1] != 0 || size > room) return Parse::bad_record;
      if (!all_finite(values, cells)) return Parse::bad_value;
      g.f64 = reinterpret_cast<const double*>(values);
      return Parse::ok;
    case GridCoding::uniform:
      size = kJobGridHeaderBytes + 8;
      if (p[1] != 0 || size > room) return Parse::bad_record;
      if (!all_finite(values, 1)) return Parse::bad_value;
      g.f64 = reinterpret_cast<const double*>(values);
      g.stride = 0;
      return Parse::ok;
    case GridCoding::dec32:
      size = kJobGridHeaderBytes + pad8(4 * cells);
      if (p[1] > kJobMaxDecimals || size > room) return Parse::bad_record;
      g.dec = reinterpret_cast<const std::int32_t*>(values);
      g.divisor = kPow10[p[1]];
      return Parse::ok;
    case GridCoding::palette8:
    case GridCoding::palette16: {
      const bool wide = coding == GridCoding::palette16;
      const std::uint64_t n = u32_at(p + 4);
      const std::uint64_t index_bytes = (wide ? 2 : 1) * cells;
      size = kJobGridHeaderBytes + 8 * n + pad8(index_bytes);
      if (p[1] != 0 || n == 0 || n > (wide ? kJobPalette16Max : kJobPalette8Max) || size > room)
        return Parse::bad_record;
      if (!all_finite(values, n)) return Parse::bad_value;
      const std::uint8_t* index = values + 8 * n;
      // Every index within the palette, so that sampling never reads past it.
      for (std::uint64_t i = 0; i < cells; ++i) {
        const std::uint32_t k =
            wide ? std::uint32_t(index[2 * i] | index[2 * i + 1] << 8) : index[i];
        if (k >= n) return Parse::bad_record;
      }
      g.palette = reinterpret_cast<const double*>(values);
      if (wide)
        g.index16 = reinterpret_cast<const std::uint16_t*>(index);
      else
        g.index8 = index;
      return Parse::ok;
    }
  }
  return Parse::bad_record;
}

// Parses the record at `offset` into `size`; fills `shape` if given.
Parse parse_record(const std::uint8_t* b, std::size_t offset, std::size_t end, std::uint8_t extra,
                   ShapeView* shape, std::size_t& record_size) {
  if (end - offset < kJobRecordHeaderBytes) return Parse::bad_record;
  const std::uint8_t* r = b + offset;
  const std::uint32_t size = u32_at(r), name_bytes = u32_at(r + 4);
  const std::int32_t pen = i32_at(r + 8), cols = i32_at(r + 12), rows = i32_at(r + 16);
  const std::uint32_t mc = u32_at(r + 20), mp = u32_at(r + 24);
  const std::uint32_t bc = u32_at(r + 28), bp = u32_at(r + 32);
  if (size % 8 != 0 || size > end - offset || name_bytes == 0 || name_bytes % 8 != 0)
    return Parse::bad_record;
  const std::uint32_t roles = u32_at(r + 36);  // 0, or one BarrierRole per barrier curve
  if (cols <= 0 || rows <= 0 || (roles != 0 && roles != bc)) return Parse::bad_record;
  const std::uint64_t cells = std::uint64_t(cols) * std::uint64_t(rows);
  if (cells > kJobMaxCells) return Parse::bad_value;
  const std::uint64_t fixed = kJobRecordHeaderBytes + std::uint64_t(name_bytes);
  if (fixed > size) return Parse::bad_record;
  const std::uint8_t* name = r + kJobRecordHeaderBytes;
  if (std::memchr(name, 0, name_bytes) == nullptr) return Parse::bad_record;
  GridValues grid[kJobGridCount + 2];  // the five, choppiness, opacity
  const std::size_t grids =
      kJobGridCount + ((extra & kJobGridChoppiness) ? 1 : 0) + ((extra & kJobGridOpacity) ? 1 : 0);
  std::uint64_t grid_bytes = 0;
  for (std::size_t gi = 0; gi < grids; ++gi) {
    GridValues& g = grid[gi];
    std::uint64_t n = 0;
    const Parse p = parse_grid(name + name_bytes + grid_bytes, size - fixed - grid_bytes, cells, g,
                               n, gi == 0 ? kJobWidthPassesFollow : 0);
    if (p != Parse::ok) return p;
    grid_bytes += n;
  }
  const std::uint64_t need = fixed + grid_bytes + curve_bytes(mc, mp) + curve_bytes(bc, bp) +
                             sizeof(BarrierRole) * std::uint64_t(roles);
  if (need != size) return Parse::bad_record;
  const bool follow_width = (name[name_bytes + 2] & kJobWidthPassesFollow) != 0;
  const std::uint8_t* mask_ends = name + name_bytes + grid_bytes;
  const std::uint8_t* mask_points = mask_ends + pad8(4 * std::uint64_t(mc));
  const std::uint8_t* barrier_ends = mask_points + 16 * std::uint64_t(mp);
  const std::uint8_t* barrier_points = barrier_ends + pad8(4 * std::uint64_t(bc));
  if (!ends_ok(mask_ends, mc, mp) || !ends_ok(barrier_ends, bc, bp)) return Parse::bad_record;
  const std::uint8_t* role_bytes = barrier_points + 16 * std::uint64_t(bp);
  for (std::uint32_t i = 0; i < roles; ++i) {
    const std::uint8_t* q = role_bytes + sizeof(BarrierRole) * i;
    const std::uint8_t flags = q[0];
    for (int k = 1; k < 8; ++k)
      if (q[k] != 0) return Parse::bad_record;
    // As the scene loader: a stopping barrier splits every field, a passable one at least one.
    if ((flags & ~kOrdinaryBarrier) != 0 || (flags & kSplitsAll) == 0 ||
        ((flags & kStops) != 0 && (flags & kSplitsAll) != kSplitsAll))
      return Parse::bad_record;
    const double taper = f64_at(q + 8);
    if (!(taper >= 0) || !finite(taper)) return Parse::bad_value;
    if (taper > 0 && (flags & kStops) == 0) return Parse::bad_record;  // nothing ends there
  }
  const BBox box{f64_at(r + 40), f64_at(r + 48), f64_at(r + 56), f64_at(r + 64)};
  if (!all_finite(r + 40, 5) || !(box.x0 < box.x1) || !(box.y0 < box.y1) || !finite(box.width()) ||
      !finite(box.height()) || !(f64_at(r + 72) >= 0) || !points_near(mask_points, mp, box) ||
      !points_near(barrier_points, bp, box))
    return Parse::bad_value;
  record_size = size;
  if (shape != nullptr) {
    // Every offset is a multiple of 8 from an 8-aligned base (check_job), so the arrays can be
    // read in place.
    shape->name = reinterpret_cast<const char*>(name);
    shape->pen = pen;
    shape->bbox = box;
    shape->step = f64_at(r + 72);
    shape->passes_follow_width = follow_width;
    shape->cols = cols;
    shape->rows = rows;
    shape->width = grid[0];
    shape->spacing = grid[1];
    shape->direction = {grid[2], grid[3], grid[4]};
    std::size_t next = kJobGridCount;
    shape->choppiness = (extra & kJobGridChoppiness) ? grid[next++] : GridValues{};
    shape->opacity = (extra & kJobGridOpacity) ? grid[next] : GridValues{};
    shape->mask = {reinterpret_cast<const Vec2*>(mask_points),
                   reinterpret_cast<const std::uint32_t*>(mask_ends), mc};
    shape->barriers = {reinterpret_cast<const Vec2*>(barrier_points),
                       reinterpret_cast<const std::uint32_t*>(barrier_ends), bc};
    shape->barrier_roles = roles != 0 ? reinterpret_cast<const BarrierRole*>(role_bytes) : nullptr;
  }
  return Parse::ok;
}
// The G-code section at `at` (see JobGcode): every number finite and in range, every text a
// NUL-terminated run of printable characters and newlines inside the section.
bool parse_gcode(const std::uint8_t* b, std::size_t at, std::size_t end, JobGcode* out,
                 std::size_t& size) {
  if (end - at < kJobGcodeHeaderBytes) return false;
  const std::uint8_t* g = b + at;
  size = u32_at(g + 8);
  if (u32_at(g) != kJobGcodeMagic || u16_at(g + 4) != kJobGcodeVersion || u16_at(g + 6) != 0 ||
      u32_at(g + 12) != 0 || size % 8 != 0 || size < kJobGcodeHeaderBytes || size > end - at)
    return false;
  JobGcode v;
  v.nib_width = f64_at(g + 16);
  v.draw_feed = f64_at(g + 24);
  v.travel_feed = f64_at(g + 32);
  for (int i = 0; i < 6; ++i) v.place[i] = f64_at(g + 40 + 8 * i);
  v.width_scale = f64_at(g + 88);
  for (int i = 0; i < 6; ++i) v.machine[i] = f64_at(g + 96 + 8 * i);
  v.passes_option = i32_at(g + 144);
  v.decimals = u32_at(g + 148);
  v.rapid_travel = u32_at(g + 152);
  v.mark_points = u32_at(g + 156);
  bool ok = v.nib_width > 0 && v.nib_width < 1e3 && v.draw_feed > 0 && v.draw_feed < 1e6 &&
            v.travel_feed > 0 && v.travel_feed < 1e6 && v.width_scale > 0 && v.width_scale < 1e6 &&
            v.passes_option >= 0 && v.passes_option <= 999 && v.decimals <= 6 &&
            v.rapid_travel <= 1 && v.mark_points >= 1 && v.mark_points <= kJobMaxMarkPoints;
  for (int i = 0; i < 6; ++i)
    ok = ok && std::isfinite(v.place[i]) && std::abs(v.place[i]) < 1e6 &&
         std::isfinite(v.machine[i]) && std::abs(v.machine[i]) < 1e6;
  const char** texts[] = {&v.start, &v.pen_down, &v.pen_up, &v.end};
  std::size_t offset = kJobGcodeHeaderBytes;
  for (int t = 0; t < 4 && ok; ++t) {
    const std::uint32_t n = u32_at(g + 160 + 4 * t);
    ok = n >= 1 && n <= kJobMaxGcodeText && n <= size - offset && g[offset + n - 1] == 0;
    for (std::uint32_t i = 0; ok && i + 1 < n; ++i)
      ok = g[offset + i] == '\n' || (g[offset + i] >= ' ' && g[offset + i] < 127);
    *texts[t] = reinterpret_cast<const char*>(g + offset);
    offset += (std::size_t(n) + 7) / 8 * 8;
  }
  if (!ok || offset != size) return false;
  if (out) *out = v;
  return true;
}

// The sizes section at `at`: its header and length for `shapes` shapes, each record's tenth
// word zero. The caps themselves need no range: each only lowers a bound of the shape's.
bool parse_sizes(const std::uint8_t* b, std::size_t at, std::size_t end, std::uint32_t shapes,
                 std::size_t& size) {
  if (end - at < kJobSizesHeaderBytes) return false;
  const std::uint8_t* z = b + at;
  size = u32_at(z + 8);
  const std::uint64_t need = kJobSizesHeaderBytes + std::uint64_t(shapes) * 4 * kJobSizesPerShape;
  if (u32_at(z) != kJobSizesMagic || u16_at(z + 4) != kJobSizesVersion || u16_at(z + 6) != 0 ||
      u32_at(z + 12) != shapes || size != need || size > end - at)
    return false;
  for (std::uint32_t i = 0; i < shapes; ++i)
    if (u32_at(z + kJobSizesHeaderBytes + 4 * (kJobSizesPerShape * i + kJobSizesPerShape - 1)))
      return false;
  return true;
}

}  // namespace

static_assert(sizeof(Vec2) == 16, "job arrays are read in place");

const char* describe(JobStatus status) {
  const auto i = static_cast<std::size_t>(status);
  return i < sizeof kDescriptions / sizeof kDescriptions[0] ? kDescriptions[i]
                                                            : "unknown job status";
}

std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* bytes, std::size_t n) {
  // Bitwise: no 1 KiB table in the firmware's RAM, and jobs are checked once.
  crc = ~crc;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= bytes[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

JobStatus read_job_header(const std::uint8_t* b, std::size_t n, JobHeader& h) {
  if (n < kJobHeaderBytes) return JobStatus::truncated;
  if (u32_at(b) != kJobMagic) return JobStatus::bad_magic;
  h.version = u16_at(b + 4);
  if (h.version != kJobVersion || u16_at(b + 6) != kJobHeaderBytes) return JobStatus::bad_version;
  h.total_bytes = u32_at(b + 8);
  h.shape_count = u32_at(b + 12);
  h.arena_bytes = u32_at(b + 16);
  if (h.total_bytes < kJobHeaderBytes || h.total_bytes % 8 != 0) return JobStatus::bad_length;
  if (b[20] > static_cast<std::uint8_t>(Seeding::neighbour)) return JobStatus::bad_seeding;
  h.seeding = static_cast<Seeding>(b[20]);
  h.sections = b[21];
  if (h.sections & ~(kJobSectionGcode | kJobSectionSizes)) return JobStatus::bad_version;
  h.grids = b[22];
  if (h.grids & ~(kJobGridChoppiness | kJobGridOpacity)) return JobStatus::bad_version;
  for (int i = 23; i < 28; ++i)
    if (b[i] != 0) return JobStatus::bad_version;  // reserved bytes a later version may use
  return JobStatus::ok;
}

JobStatus check_job(const std::uint8_t* b, std::size_t n, JobHeader& h) {
  if (reinterpret_cast<std::uintptr_t>(b) % 8 != 0) return JobStatus::misaligned;
  const JobStatus st = read_job_header(b, n, h);
  if (st != JobStatus::ok) return st;
  if (n < h.total_bytes) return JobStatus::truncated;
  std::uint32_t crc = crc32_update(0, b, 28);
  crc = crc32_update(crc, b + kJobHeaderBytes, h.total_bytes - kJobHeaderBytes);
  if (crc != u32_at(b + 28)) return JobStatus::bad_crc;
  std::size_t offset = kJobHeaderBytes;
  for (std::uint32_t i = 0; i < h.shape_count; ++i) {
    std::size_t size = 0;
    const Parse p = parse_record(b, offset, h.total_bytes, h.grids, nullptr, size);
    if (p != Parse::ok) return p == Parse::bad_value ? JobStatus::bad_value : JobStatus::bad_record;
    offset += size;
  }
  h.records_end = static_cast<std::uint32_t>(offset);
  if (h.sections & kJobSectionGcode) {
    std::size_t size = 0;
    if (!parse_gcode(b, offset, h.total_bytes, nullptr, size)) return JobStatus::bad_record;
    offset += size;
  }
  h.sizes_at = 0;
  if (h.sections & kJobSectionSizes) {
    std::size_t size = 0;
    if (!parse_sizes(b, offset, h.total_bytes, h.shape_count, size)) return JobStatus::bad_record;
    h.sizes_at = static_cast<std::uint32_t>(offset);
    offset += size;
  }
  return offset == h.total_bytes ? JobStatus::ok : JobStatus::bad_length;
}

bool read_job_gcode(const std::uint8_t* bytes, const JobHeader& header, JobGcode& gcode) {
  std::size_t size = 0;
  return (header.sections & kJobSectionGcode) &&
         parse_gcode(bytes, header.records_end, header.total_bytes, &gcode, size);
}

EngineSizes read_job_sizes(const std::uint8_t* bytes, const JobHeader& header,
                           std::uint32_t index) {
  EngineSizes s;
  if (header.sizes_at == 0 || index >= header.shape_count) return s;
  const std::uint8_t* w =
      bytes + header.sizes_at + kJobSizesHeaderBytes + 4 * kJobSizesPerShape * std::size_t(index);
  std::size_t* fields[] = {&s.points,          &s.runs,          &s.neighbours,
                           &s.secondary,       &s.line_below,    &s.line_above,
                           &s.barrier_entries, &s.field_entries, &s.mask_entries};
  static_assert(sizeof fields / sizeof fields[0] == kJobSizesPerShape - 1);
  for (std::size_t i = 0; i < kJobSizesPerShape - 1; ++i) *fields[i] = u32_at(w + 4 * i);
  return s;
}

JobShapes::JobShapes(const std::uint8_t* bytes, const JobHeader& header)
    : bytes_(bytes),
      offset_(kJobHeaderBytes),
      end_(header.records_end ? header.records_end : header.total_bytes),
      grids_(header.grids) {}

bool JobShapes::next(ShapeView& shape) {
  if (offset_ >= end_) return false;
  std::size_t size = 0;
  if (parse_record(bytes_, offset_, end_, grids_, &shape, size) != Parse::ok) return false;
  offset_ += size;
  return true;
}

}  // namespace burin::core
