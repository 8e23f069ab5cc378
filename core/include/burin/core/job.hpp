// The binary job format: resolved hatching shapes (after their ops are replayed) as one buffer
// that a microcontroller can hatch in place. Little-endian, every array 8-byte aligned from the
// start of the buffer, so the reader points ShapeViews straight into it: no copy, no heap. One
// reader (core/src/engine/job_reader.cpp, freestanding) serves the host and the firmware.
//
// Layout (all offsets in bytes; see docs/firmware.md):
//   header, 32 bytes:
//     0 u32 magic "BJOB"   4 u16 version (2)   6 u16 header bytes (32)
//     8 u32 total bytes (header included)      12 u32 shape count
//    16 u32 arena bytes (largest engine_bytes_needed() of any shape, measured by the writer)
//    20 u8 seeding (0 grid, 1 line, 2 neighbour)  21 u8 sections (bit 0: a G-code section
//    follows the shape records)  22 u8 extra grids (bit 0: every record holds a choppiness
//    grid, bit 1: an opacity grid; JobGrid)  23..27 zero
//    28 u32 CRC-32 (IEEE) of bytes [0, 28) and [32, total)
//   then per shape a record, 8-aligned:
//     0 u32 record bytes  4 u32 name bytes (with NUL, padded to 8)  8 i32 pen
//    12 i32 cols  16 i32 rows  20 u32 mask curves  24 u32 mask points
//    28 u32 barrier curves  32 u32 barrier points  36 u32 barrier roles (0, or = curves)
//    40 f64 bbox x0 y0 x1 y1 (mm)  72 f64 step (mm)  80 name
//    then five grids, width, spacing (mm), tensor xx, xy, yy, each an 8-byte grid header
//      0 u8 coding (GridCoding)  1 u8 decimals k (dec32 only, <= 9)  2 u8 flags: zero, but
//      in the width grid bit 0 (kJobWidthPassesFollow) says the planner's passes follow this
//      width (HatchingShape::passes_follow_width, tone shapes)  3 zero
//      4 u32 palette entries n (palette8 / palette16 only, else zero)
//    and its values: f64[cells], or one f64 (uniform), or i32[cells] padded to 8 (dec32:
//    value = m / 10^k, correctly rounded; the writer picks it only where that is exact), or
//    f64 palette[n] then u8 / u16 index[cells] padded to 8 (value = palette[index]);
//    then, as header byte 22 says, choppiness and opacity grids in the same codings (a shape
//    without one holds it uniform at 0 / 1, which hatches as none); a writer sets the byte
//    only when a shape has one, so other jobs keep their bytes;
//    u32 mask ends[curves] (padded to 8), f64 mask points[2 n] (x y, mm),
//    u32 barrier ends[curves] (padded to 8), f64 barrier points[2 n],
//    and when roles > 0, per barrier 16 bytes (BarrierRole, burin/core/barrier_role.hpp):
//    u8 flags (BarrierFlag), 7 zero, f64 taper (mm). A writer leaves them out (0) when every
//    barrier is the paper's, so such jobs keep their bytes.
//   then, when sections bit 0 is set, the G-code section (8-aligned, layout at JobGcode),
//   then, when bit 1 is set, the sizes section: 0 u32 magic "SIZE"  4 u16 version (1)
//     6 u16 0  8 u32 section bytes (16 + 40 x shapes)  12 u32 shape count, then per shape
//     ten u32: the EngineSizes caps measured by the writer's own run of that shape (points,
//     runs, neighbours, secondary, line below, line above, barrier, field and mask entries)
//     and a zero.
#pragma once
#include <cstddef>
#include <cstdint>

#include "burin/core/engine.hpp"
#include "burin/core/seeding.hpp"
#include "burin/core/shape_view.hpp"

namespace burin::core {

constexpr std::uint32_t kJobMagic = 0x424f4a42u;  // "BJOB" read as a little-endian u32
constexpr std::uint16_t kJobVersion = 2;          // 2: coded grids (version 1: f64 grids only)
constexpr std::size_t kJobHeaderBytes = 32;
constexpr std::size_t kJobRecordHeaderBytes = 80;

// Why a job buffer was refused; stable numbers (they travel on the wire), described by
// describe(JobStatus).
enum class JobStatus : std::uint8_t {
  ok = 0,
  truncated = 1,    // shorter than its header or than the length it declares
  bad_magic = 2,    // does not start with "BJOB"
  bad_version = 3,  // a version this reader does not know
  bad_length = 4,   // declared length is not a multiple of 8 or disagrees with the records
  bad_crc = 5,      // CRC-32 mismatch: damaged in transit
  bad_record = 6,   // a shape record's counts or sizes are inconsistent
  misaligned = 7,   // the buffer does not start on an 8-byte boundary
  too_big = 8,      // job or arena larger than the receiver has room for
  bad_seeding = 9,  // seeding byte out of range
  bad_value = 10,   // a number not finite, a grid over 4e6 cells, a point far off the bbox
};

// How one grid's values are stored (stable numbers). Every coding is exact: a job hatches the
// very marks the scene does.
enum class GridCoding : std::uint8_t {
  f64 = 0,      // one double per cell
  uniform = 1,  // one double for the whole grid
  dec32 = 2,    // one i32 m per cell and a decimal count k: value m / 10^k
  // The grid's distinct doubles once, and per cell an index into them (computed fields that
  // are no decimals but repeat values: a linear fill, a symmetric radial one).
  palette8 = 3,   // n <= 256 entries, one u8 index per cell
  palette16 = 4,  // n <= 65536 entries, one u16 index per cell
};
constexpr std::uint32_t kJobPalette8Max = 256;
constexpr std::uint32_t kJobPalette16Max = 65536;
constexpr std::size_t kJobGridCount = 5;  // width, spacing, tensor xx, xy, yy
// Bits of header byte 22: the extra grids every record holds after the five.
constexpr std::uint8_t kJobGridChoppiness = 1;
constexpr std::uint8_t kJobGridOpacity = 2;
constexpr std::size_t kJobGridHeaderBytes = 8;
// Bit of the width grid's header byte 2: the shape's passes follow the width. A spare byte,
// so a job with no tone shape keeps its bytes and size; a reader without it refuses the job.
constexpr std::uint8_t kJobWidthPassesFollow = 1;
constexpr int kJobMaxDecimals = 9;

// Limits the reader enforces (as the scene loader does), so that no job can make the engine's
// set-up loops run unbounded: grid cells, and how far curves may reach beyond the bbox (in
// bbox sizes on each side).
constexpr std::uint64_t kJobMaxCells = 4000000;
constexpr double kJobCurveReach = 1.0;

const char* describe(JobStatus status);

// CRC-32 (IEEE 802.3, reflected, init and final xor 0xffffffff), continued from `crc`.
std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* bytes, std::size_t n);

// The G-code co-processor's settings (docs/firmware.md, "G-code co-processor"). Section layout,
// offsets from its start: 0 u32 magic "GCOD"  4 u16 section version (1)  6 u16 0
//   8 u32 section bytes (a multiple of 8)  12 u32 0  16 f64 nib width  24 f64 draw feed
//   32 f64 travel feed  40 f64 place[6]  88 f64 width scale  96 f64 machine[6]
//   144 i32 passes option  148 u32 decimals  152 u32 rapid travel  156 u32 mark points
//   160 u32 bytes of start, pen down, pen up, end (each with its NUL)  176 the four texts,
//   each padded to 8.
constexpr std::uint32_t kJobGcodeMagic = 0x444f4347u;  // "GCOD" read as a little-endian u32
constexpr std::uint16_t kJobGcodeVersion = 1;
constexpr std::size_t kJobGcodeHeaderBytes = 176;
constexpr std::uint8_t kJobSectionGcode = 1;           // bit of header byte 21
constexpr std::uint32_t kJobMaxMarkPoints = 1u << 20;  // limit of mark_points
constexpr std::uint32_t kJobMaxGcodeText = 1024;       // bytes of one text, NUL included

// The sizes section: per shape the capacities a run of it needs (EngineSizes), measured by
// the writer, so that a receiver carves the arena the shape really uses instead of the
// shape's worst-case bounds (docs/firmware.md, "RAM budget").
constexpr std::uint32_t kJobSizesMagic = 0x455a4953u;  // "SIZE" read as a little-endian u32
constexpr std::uint16_t kJobSizesVersion = 1;
constexpr std::size_t kJobSizesHeaderBytes = 16;
constexpr std::size_t kJobSizesPerShape = 10;  // u32 each
constexpr std::uint8_t kJobSectionSizes = 2;   // bit of header byte 21

struct JobGcode {
  double nib_width = 0;    // mm on the sheet
  double draw_feed = 0;    // mm/min, pen-down moves
  double travel_feed = 0;  // mm/min, pen-up moves when not rapid
  // sheet mm = [place0 place1; place2 place3] scene mm + [place4 place5]: the host's
  // place_drawing(); mark widths on the sheet are scene widths times width_scale.
  double place[6] = {1, 0, 0, 1, 0, 0};
  double width_scale = 1;
  // machine mm = [machine0 machine1; machine2 machine3] sheet mm + [machine4 machine5]: the
  // profile's to_machine() (origin corner, flips, offsets), affine for GRBL.
  double machine[6] = {1, 0, 0, 1, 0, 0};
  std::int32_t passes_option = 0;  // 0 auto (from width and nib), else that many passes
  std::uint32_t decimals = 3;      // digits after the point in X / Y words, <= 6
  std::uint32_t rapid_travel = 0;  // 1: pen-up moves as G0, 0: G1 at travel_feed
  std::uint32_t mark_points = 0;   // capacity of the pass buffers, points of one mark
  // '\n'-separated GRBL lines from the profile, NUL-terminated, pointing into the job.
  const char* start = "";     // before the first mark (units, absolute, pen up)
  const char* pen_down = "";  // after the travel to a pass
  const char* pen_up = "";    // after a pass
  const char* end = "";       // after the last mark (home)
};

// The section's 2 x 3 maps applied: [a0 a1; a2 a3] v + [a4 a5].
inline Vec2 apply_affine(const double* a, Vec2 v) {
  return {a[0] * v.x + a[1] * v.y + a[4], a[2] * v.x + a[3] * v.y + a[5]};
}

struct JobHeader {
  std::uint16_t version = 0;
  std::uint32_t total_bytes = 0;
  std::uint32_t shape_count = 0;
  std::uint32_t arena_bytes = 0;
  Seeding seeding = Seeding::neighbour;
  std::uint8_t sections = 0;      // header byte 21
  std::uint8_t grids = 0;         // header byte 22: kJobGridChoppiness | kJobGridOpacity
  std::uint32_t records_end = 0;  // set by check_job: where the shape records end
  std::uint32_t sizes_at = 0;     // set by check_job: where the sizes section starts (or 0)
};

// Checks only the fixed header (what a receiver has after 32 bytes): magic, version, sizes.
JobStatus read_job_header(const std::uint8_t* bytes, std::size_t n, JobHeader& header);

// Checks the whole job (header, CRC, every record) without copying anything.
JobStatus check_job(const std::uint8_t* bytes, std::size_t n, JobHeader& header);

// The G-code section of a job check_job() accepted with kJobSectionGcode set; false otherwise.
bool read_job_gcode(const std::uint8_t* bytes, const JobHeader& header, JobGcode& gcode);

// The measured capacities of shape `index` of a job check_job() accepted; all 0 (the shape's
// bounds) when the job has no sizes section.
EngineSizes read_job_sizes(const std::uint8_t* bytes, const JobHeader& header, std::uint32_t index);

// Walks the shapes of a job check_job() accepted.
class JobShapes {
 public:
  JobShapes(const std::uint8_t* bytes, const JobHeader& header);
  bool next(ShapeView& shape);  // false after the last shape

 private:
  const std::uint8_t* bytes_;
  std::size_t offset_;
  std::size_t end_;
  std::uint8_t grids_;
};

}  // namespace burin::core
