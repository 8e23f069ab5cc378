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
//    20 u8 seeding (0 grid, 1 line, 2 neighbour)  21..27 zero
//    28 u32 CRC-32 (IEEE) of bytes [0, 28) and [32, total)
//   then per shape a record, 8-aligned:
//     0 u32 record bytes  4 u32 name bytes (with NUL, padded to 8)  8 i32 pen
//    12 i32 cols  16 i32 rows  20 u32 mask curves  24 u32 mask points
//    28 u32 barrier curves  32 u32 barrier points  36 u32 zero
//    40 f64 bbox x0 y0 x1 y1 (mm)  72 f64 step (mm)  80 name
//    then five grids, width, spacing (mm), tensor xx, xy, yy, each an 8-byte grid header
//      0 u8 coding (GridCoding)  1 u8 decimals k (dec32 only, <= 9)  2..7 zero
//    and its values: f64[cells], or one f64 (uniform), or i32[cells] padded to 8 (dec32:
//    value = m / 10^k, correctly rounded; the writer picks it only where that is exact);
//    u32 mask ends[curves] (padded to 8), f64 mask points[2 n] (x y, mm),
//    u32 barrier ends[curves] (padded to 8), f64 barrier points[2 n].
#pragma once
#include <cstddef>
#include <cstdint>

#include "burin/core/hatch.hpp"
#include "burin/core/shape_view.hpp"

namespace burin {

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
};
constexpr std::size_t kJobGridCount = 5;  // width, spacing, tensor xx, xy, yy
constexpr std::size_t kJobGridHeaderBytes = 8;
constexpr int kJobMaxDecimals = 9;

// Limits the reader enforces (as the scene loader does), so that no job can make the engine's
// set-up loops run unbounded: grid cells, and how far curves may reach beyond the bbox (in
// bbox sizes on each side).
constexpr std::uint64_t kJobMaxCells = 4000000;
constexpr double kJobCurveReach = 1.0;

const char* describe(JobStatus status);

// CRC-32 (IEEE 802.3, reflected, init and final xor 0xffffffff), continued from `crc`.
std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* bytes, std::size_t n);

struct JobHeader {
  std::uint16_t version = 0;
  std::uint32_t total_bytes = 0;
  std::uint32_t shape_count = 0;
  std::uint32_t arena_bytes = 0;
  Seeding seeding = Seeding::neighbour;
};

// Checks only the fixed header (what a receiver has after 32 bytes): magic, version, sizes.
JobStatus read_job_header(const std::uint8_t* bytes, std::size_t n, JobHeader& header);

// Checks the whole job (header, CRC, every record) without copying anything.
JobStatus check_job(const std::uint8_t* bytes, std::size_t n, JobHeader& header);

// Walks the shapes of a job check_job() accepted.
class JobShapes {
 public:
  JobShapes(const std::uint8_t* bytes, const JobHeader& header);
  bool next(ShapeView& shape);  // false after the last shape

 private:
  const std::uint8_t* bytes_;
  std::size_t offset_;
  std::size_t end_;
};

}  // namespace burin
