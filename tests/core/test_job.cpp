// The binary job format: what the writer packs, the shared reader gives back exactly, and the
// engine hatches from it the same marks as from the scene; damage of any kind is refused with
// a status (never read past the buffer: the ASan suite runs these too).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "aligned_job.hpp"
#include "burin/core/engine.hpp"
#include "burin/core/hatch.hpp"
#include "burin/core/job.hpp"
#include "burin/core/job_writer.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/core/shape_view_host.hpp"
#include "shape_builder.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

std::string scene_file(const char* name) {
  return std::string(BURIN_SOURCE_DIR) + "/configs/scenes/" + name;
}

void collect(void* ctx, const MarkView& v) {
  static_cast<std::vector<Mark>*>(ctx)->push_back(owned_mark(v));
}

// Marks of every shape of an accepted job, hatched from the job's views.
std::vector<Mark> hatch_job(std::uint8_t* bytes, const JobHeader& h) {
  std::vector<Mark> marks;
  JobShapes shapes(bytes, h);
  ShapeView v;
  int i = 0;
  while (shapes.next(v)) {
    EngineOptions eo;  // as the firmware sets them
    eo.seeding = h.seeding;
    eo.sizes = read_job_sizes(bytes, h, static_cast<std::uint32_t>(i));
    eo.shape_index = i++;
    std::vector<std::uint8_t> arena(engine_bytes_needed(v, eo));
    EXPECT_EQ(run_engine(v, eo, arena.data(), arena.size(), {&collect, &marks}).status,
              EngineStatus::ok);
  }
  return marks;
}

void expect_same_marks(const std::vector<Mark>& a, const std::vector<Mark>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].shape, b[i].shape);
    ASSERT_EQ(a[i].points.size(), b[i].points.size());
    for (std::size_t k = 0; k < a[i].points.size(); ++k) {
      EXPECT_EQ(a[i].points[k].x, b[i].points[k].x);
      EXPECT_EQ(a[i].points[k].y, b[i].points[k].y);
      EXPECT_EQ(a[i].points[k].width, b[i].points[k].width);
    }
  }
}

TEST(Job, RoundTripGivesTheSceneShapesBitForBit) {
  const Scene scene = load_scene(scene_file("fig02-barrier.json"));
  Aligned job(pack_job(scene, {}));
  JobHeader h;
  ASSERT_EQ(check_job(job.data(), job.size, h), JobStatus::ok);
  EXPECT_EQ(h.total_bytes, job.size);
  ASSERT_EQ(h.shape_count, scene.shapes.size());
  JobShapes shapes(job.data(), h);
  for (const HatchingShape& s : scene.shapes) {
    ShapeView v;
    ASSERT_TRUE(shapes.next(v));
    EXPECT_EQ(std::string(v.name), s.name);
    EXPECT_EQ(v.pen, s.pen);
    EXPECT_EQ(v.cols, s.cols);
    EXPECT_EQ(v.rows, s.rows);
    EXPECT_EQ(v.bbox.x0, s.bbox.x0);
    EXPECT_EQ(v.bbox.y1, s.bbox.y1);
    EXPECT_EQ(v.step, engine_step(s, {}));
    ASSERT_EQ(v.width.size(), s.width.size());
    for (std::size_t i = 0; i < s.width.size(); ++i) {
      EXPECT_EQ(v.width[i], s.width.values[i]);
      EXPECT_EQ(v.spacing[i], s.spacing.values[i]);
      EXPECT_EQ(v.direction[i], s.direction.values[i]);
    }
    ASSERT_EQ(v.mask.size(), s.mask.size());
    for (std::size_t c = 0; c < s.mask.size(); ++c) {
      ASSERT_EQ(v.mask[c].size(), s.mask[c].size());
      for (std::size_t k = 0; k < s.mask[c].size(); ++k) EXPECT_EQ(v.mask[c][k], s.mask[c][k]);
    }
    ASSERT_EQ(v.barriers.size(), s.barriers.size());
    for (std::size_t c = 0; c < s.barriers.size(); ++c)
      ASSERT_EQ(v.barriers[c].size(), s.barriers[c].size());
  }
  ShapeView extra;
  EXPECT_FALSE(shapes.next(extra));
}

TEST(Job, HatchingTheJobGivesTheSameMarksAsHatchingTheScene) {
  for (const char* file :
       {"default.json", "fig02-barrier.json", "fig27-secondary-seeds.json",
        "barrier-width-only.json", "barrier-taper.json", "choppiness.json", "soft-mask.json"}) {
    SCOPED_TRACE(file);
    const Scene scene = load_scene(scene_file(file));
    for (Seeding seeding : {Seeding::neighbour, Seeding::grid}) {
      HatchOptions o;
      o.seeding = seeding;
      Aligned job(pack_job(scene, o));
      JobHeader h;
      ASSERT_EQ(check_job(job.data(), job.size, h), JobStatus::ok);
      EXPECT_EQ(h.seeding, seeding);
      expect_same_marks(hatch_scene(scene, o), hatch_job(job.data(), h));
    }
  }
}

TEST(Job, ArenaBytesInTheHeaderIsTheLargestShapeNeed) {
  const Scene scene = load_scene(scene_file("default.json"));
  Aligned job(pack_job(scene, {}));
  JobHeader h;
  ASSERT_EQ(check_job(job.data(), job.size, h), JobStatus::ok);
  // The need under each shape's measured sizes, far below its need under the shape's bounds.
  std::size_t largest = 0, bound = 0;
  JobShapes shapes(job.data(), h);
  ShapeView v;
  for (std::uint32_t i = 0; shapes.next(v); ++i) {
    EngineOptions eo;
    eo.sizes = read_job_sizes(job.data(), h, i);
    EXPECT_GT(eo.sizes.points, 0u);
    largest = std::max(largest, engine_bytes_needed(v, eo));
  }
  for (const HatchingShape& s : scene.shapes) bound = std::max(bound, engine_bytes_needed(s, {}));
  EXPECT_EQ(h.arena_bytes, largest);
  EXPECT_LT(h.arena_bytes, bound / 2);
}

TEST(Job, DamagedSizesSectionIsRefused) {
  const Scene scene = load_scene(scene_file("fig02-barrier.json"));
  const std::vector<std::uint8_t> clean = pack_job(scene, {});
  JobHeader h;
  ASSERT_EQ(check_job(Aligned(clean).data(), clean.size(), h), JobStatus::ok);
  const std::size_t at = h.sizes_at;
  ASSERT_GT(at, 0u);
  struct Fault {
    const char* what;
    std::size_t offset;  // from the section's start
    std::uint32_t value;
  };
  const Fault faults[] = {
      {"magic", 0, 0x12345678u},
      {"version", 4, 2},
      {"section bytes", 8, 16},
      {"shape count", 12, 7},
      {"a shape's reserved word", kJobSizesHeaderBytes + 4 * (kJobSizesPerShape - 1), 1},
  };
  for (const Fault& f : faults) {
    std::vector<std::uint8_t> bad = clean;
    std::memcpy(bad.data() + at + f.offset, &f.value, 4);
    recrc(bad);
    EXPECT_EQ(check_job(Aligned(bad).data(), bad.size(), h), JobStatus::bad_record) << f.what;
  }
  // The section bit without its section (the job cut before it).
  std::vector<std::uint8_t> cut(clean.begin(), clean.begin() + long(at));
  const auto total = static_cast<std::uint32_t>(cut.size());
  std::memcpy(cut.data() + 8, &total, 4);
  recrc(cut);
  EXPECT_EQ(check_job(Aligned(cut).data(), cut.size(), h), JobStatus::bad_record);
  // Without its bit, the job without the section is the shapes' bounds: no sizes.
  cut[21] = 0;
  recrc(cut);
  ASSERT_EQ(check_job(Aligned(cut).data(), cut.size(), h), JobStatus::ok);
  EXPECT_EQ(read_job_sizes(Aligned(cut).data(), h, 0).points, 0u);
}

TEST(Job, EveryTruncationIsRefused) {
  const Scene scene = load_scene(scene_file("default.json"));
  Aligned job(pack_job(scene, {}));
  JobHeader h;
  for (std::size_t n = 0; n < job.size; n += (n < 256 ? 1 : 97))
    EXPECT_NE(check_job(job.data(), n, h), JobStatus::ok) << n;
}

TEST(Job, RandomByteDamageIsRefusedByTheCrcOrTheHeaderChecks) {
  const Scene scene = load_scene(scene_file("fig02-barrier.json"));
  const std::vector<std::uint8_t> clean = pack_job(scene, {});
  std::mt19937 rng(14);
  std::uniform_int_distribution<std::size_t> at(0, clean.size() - 1);
  std::uniform_int_distribution<int> bit(0, 7);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::uint8_t> bad = clean;
    bad[at(rng)] ^= static_cast<std::uint8_t>(1 << bit(rng));
    Aligned job(bad);
    JobHeader h;
    EXPECT_NE(check_job(job.data(), job.size, h), JobStatus::ok) << trial;
  }
}

TEST(Job, HeaderFaultsHaveTheirOwnStatus) {
  const Scene scene = load_scene(scene_file("fig02-mask.json"));
  const std::vector<std::uint8_t> clean = pack_job(scene, {});
  JobHeader h;
  auto status_after = [&](auto&& damage) {
    std::vector<std::uint8_t> b = clean;
    damage(b);
    Aligned job(b);
    return check_job(job.data(), job.size, h);
  };
  EXPECT_EQ(status_after([](auto& b) { b[0] = 'X'; }), JobStatus::bad_magic);
  EXPECT_EQ(status_after([](auto& b) { b[4] = 1; }), JobStatus::bad_version);  // f64 grids
  EXPECT_EQ(status_after([](auto& b) { b[4] = 3; }), JobStatus::bad_version);
  EXPECT_EQ(status_after([](auto& b) { b[8] += 1; }), JobStatus::bad_length);
  EXPECT_EQ(status_after([](auto& b) { b[20] = 7; }), JobStatus::bad_seeding);
  EXPECT_EQ(status_after([](auto& b) { b[40] ^= 1; }), JobStatus::bad_crc);
  Aligned job(clean);
  EXPECT_EQ(check_job(job.data() + 4, job.size - 4, h), JobStatus::misaligned);
  EXPECT_STREQ(describe(static_cast<JobStatus>(200)), "unknown job status");
}

// A record made consistent again (CRC recomputed) but with a value the engine must not see.
TEST(Job, RecordValuesAreCheckedEvenWithAGoodCrc) {
  HatchingShape s = test::square_shape(20, 4, 1.0, 0.3, 30);
  Scene scene;
  scene.shapes = {s};
  const std::vector<std::uint8_t> clean = pack_job(scene, {});
  auto status_with = [&](std::size_t offset, double v) {
    std::vector<std::uint8_t> b = clean;
    std::memcpy(b.data() + offset, &v, 8);
    std::uint32_t crc = crc32_update(0, b.data(), 28);
    crc = crc32_update(crc, b.data() + kJobHeaderBytes, b.size() - kJobHeaderBytes);
    std::memcpy(b.data() + 28, &crc, 4);
    Aligned job(b);
    JobHeader h;
    return check_job(job.data(), job.size, h);
  };
  const std::size_t record = kJobHeaderBytes, name = record + kJobRecordHeaderBytes;
  // Uniform fields: five uniform grids of 16 bytes each, then one mask curve's end (8).
  const std::size_t grids = name + 8;
  for (std::size_t g = 0; g < kJobGridCount; ++g)
    ASSERT_EQ(clean[grids + 16 * g], std::uint8_t(GridCoding::uniform)) << g;
  const std::size_t width0 = grids + kJobGridHeaderBytes, mask_points = grids + 5 * 16 + 8;
  EXPECT_EQ(status_with(width0, 0.3), JobStatus::ok);  // the same value: still fine
  EXPECT_EQ(status_with(width0, std::nan("")), JobStatus::bad_value);
  EXPECT_EQ(status_with(record + 56, -1.0), JobStatus::bad_value);  // x1 < x0
  EXPECT_EQ(status_with(mask_points, 1e9), JobStatus::bad_value);   // far off the bbox
  EXPECT_EQ(status_with(mask_points, 25.0), JobStatus::ok);         // near it
}

// The job's bytes with the CRC made right again after an edit.
std::vector<std::uint8_t> with_crc(std::vector<std::uint8_t> b) {
  std::uint32_t crc = crc32_update(0, b.data(), 28);
  crc = crc32_update(crc, b.data() + kJobHeaderBytes, b.size() - kJobHeaderBytes);
  std::memcpy(b.data() + 28, &crc, 4);
  return b;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Every value of the view equals the shape's bit for bit.
void expect_same_grids(const ShapeView& v, const HatchingShape& s) {
  ASSERT_EQ(v.width.size(), s.width.values.size());
  ASSERT_EQ(v.spacing.size(), s.spacing.values.size());
  ASSERT_EQ(v.direction.size(), s.direction.values.size());
  for (std::size_t i = 0; i < v.width.size(); ++i) {
    ASSERT_TRUE(same_bits(v.width[i], s.width.values[i])) << i << ": " << s.width.values[i];
    ASSERT_TRUE(same_bits(v.spacing[i], s.spacing.values[i])) << i;
    const Tensor t = v.direction[i], u = s.direction.values[i];
    ASSERT_TRUE(same_bits(t.xx, u.xx) && same_bits(t.xy, u.xy) && same_bits(t.yy, u.yy)) << i;
  }
}

// The job's first shape reads back with s's grids, bit for bit.
void expect_job_holds_the_grids(const std::vector<std::uint8_t>& bytes, const HatchingShape& s) {
  Aligned job(bytes);
  JobHeader h;
  ASSERT_EQ(check_job(job.data(), job.size, h), JobStatus::ok);
  JobShapes shapes(job.data(), h);
  ShapeView v;
  ASSERT_TRUE(shapes.next(v));
  expect_same_grids(v, s);
}

// The 50 mm test shape: decimal widths and tensors go as i32, the constant spacing once; the
// job is 40% of what f64 grids take, and reads back bit for bit.
TEST(Job, DecimalAndUniformGridsAreCodedCompactlyAndExactly) {
  const Scene scene =
      load_scene(std::string(BURIN_SOURCE_DIR) + "/tests/data/firmware/square-50mm.json");
  const HatchingShape& s = scene.shapes.at(0);
  const std::vector<std::uint8_t> bytes = pack_job(scene, {});
  const std::size_t cells = s.width.values.size();
  EXPECT_LT(bytes.size(), 40 * cells * 45 / 100);
  const std::size_t grids = kJobHeaderBytes + kJobRecordHeaderBytes + 16;  // name: 12 bytes
  const std::size_t dec = kJobGridHeaderBytes + 4 * cells;
  const std::size_t at[] = {grids, grids + dec, grids + dec + 16, grids + 2 * dec + 16,
                            grids + 3 * dec + 16};
  const GridCoding coding[] = {GridCoding::dec32, GridCoding::uniform, GridCoding::dec32,
                               GridCoding::dec32, GridCoding::dec32};
  const int decimals[] = {4, 0, 6, 6, 6};
  for (int g = 0; g < 5; ++g) {
    EXPECT_EQ(bytes[at[g]], std::uint8_t(coding[g])) << g;
    EXPECT_EQ(bytes[at[g] + 1], decimals[g]) << g;
  }
  expect_job_holds_the_grids(bytes, s);
}

// Computed fields (a shape with ops): no decimals, but few distinct doubles. A palette holds
// each once; the grids come back bit for bit and the job hatches the scene's marks.
TEST(Job, RepeatingComputedGridsGoAsPalettesExactly) {
  const Scene scene = load_scene(scene_file("fig02-barrier.json"));
  HatchingShape s = scene.shapes.at(0);
  const std::size_t cells = s.width.values.size();
  ASSERT_GE(cells, 1000u);
  // Width: 40 values 0.2 + i / 97, which no decimal coding gives exactly; the spacings stay the
  // scene's.
  for (std::size_t i = 0; i < cells; ++i) {
    s.width.values[i] = 0.2 + double(i % 40) / 97;
    const double a = double(i % 300) / 47;  // 300 directions: more than a u8 index holds
    s.direction.values[i] = {std::cos(a) * std::cos(a), std::cos(a) * std::sin(a),
                             std::sin(a) * std::sin(a)};
  }
  Scene one;
  one.shapes = {s};
  const std::vector<std::uint8_t> bytes = pack_job(one, {});
  const std::size_t name = (s.name.size() + 1 + 7) / 8 * 8;
  const std::size_t width = kJobHeaderBytes + kJobRecordHeaderBytes + name;
  EXPECT_EQ(bytes[width], std::uint8_t(GridCoding::palette8));
  std::uint32_t n = 0;
  std::memcpy(&n, &bytes[width + 4], 4);
  EXPECT_EQ(n, 40u);
  const std::size_t width_bytes = kJobGridHeaderBytes + 8 * 40 + (cells + 7) / 8 * 8;
  const std::size_t spacing = width + width_bytes;
  const std::uint8_t sc = bytes[spacing];
  ASSERT_LE(sc, std::uint8_t(GridCoding::dec32));
  const std::size_t xx = spacing + kJobGridHeaderBytes +
                         (sc == std::uint8_t(GridCoding::uniform) ? 8 : (4 * cells + 7) / 8 * 8);
  EXPECT_EQ(bytes[xx], std::uint8_t(GridCoding::palette16));
  // Far less than the five grids as doubles would take.
  EXPECT_LT(bytes.size(), 5 * 8 * cells / 2);
  expect_job_holds_the_grids(bytes, s);
  Aligned job(bytes);
  JobHeader h;
  ASSERT_EQ(check_job(job.data(), job.size, h), JobStatus::ok);
  expect_same_marks(hatch_scene(one, {}), hatch_job(job.data(), h));

  // Damage: an index past the palette, an empty palette, a u8 palette over 256 entries.
  auto status_with = [&](std::size_t at, std::uint8_t v) {
    std::vector<std::uint8_t> b = bytes;
    b[at] = v;
    Aligned damaged(with_crc(b));
    JobHeader dh;
    return check_job(damaged.data(), damaged.size, dh);
  };
  const std::size_t first_index = width + kJobGridHeaderBytes + 8 * 40;
  EXPECT_EQ(status_with(first_index, 40), JobStatus::bad_record);
  EXPECT_EQ(status_with(first_index, 39), JobStatus::ok);
  EXPECT_EQ(status_with(width + 4, 0), JobStatus::bad_record);
  EXPECT_EQ(status_with(width + 5, 1), JobStatus::bad_record);  // 296 entries in a u8 palette
  EXPECT_EQ(status_with(width + 2, 2), JobStatus::bad_record);  // a flag no reader knows
  EXPECT_EQ(status_with(width + 3, 1), JobStatus::bad_record);  // reserved byte
}

// Random grids of every kind — decimals of 0 to 12 places, arbitrary doubles, constants,
// -0.0, values past i32 — come back bit for bit, whatever coding the writer picked.
TEST(Job, RandomGridsRoundTripBitForBit) {
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> kind(0, 5), places(0, 12), side(1, 9);
  std::uniform_int_distribution<std::int64_t> mantissa(-3000000000LL, 3000000000LL);
  std::uniform_real_distribution<double> real(-5, 5);
  std::size_t coded[5] = {0, 0, 0, 0, 0};
  for (int trial = 0; trial < 300; ++trial) {
    HatchingShape s = test::square_shape(20, side(rng), 1.0, 0.3, 30);
    int p = 0;  // decimal places of this grid (as a scene file's numbers would have)
    auto value = [&](int k, bool positive) {
      double v = 0;
      switch (k) {
        case 0:
          v = double(mantissa(rng) % 2000000000) / std::pow(10.0, p);
          break;
        case 1:
          v = real(rng);
          break;
        case 2:
          v = 0.25;
          break;
        case 3:
          v = -0.0;
          break;
        case 4:
          v = double(mantissa(rng)) * 1e3;
          break;
        default:
          v = std::nextafter(double(mantissa(rng) % 1000) / 100, 1e9);
          break;
      }
      return positive ? std::fabs(v) + 0.5 : v;
    };
    const int wk = kind(rng), sk = kind(rng), tk = kind(rng);
    p = places(rng);
    for (double& w : s.width.values) w = value(wk, false);
    p = places(rng);
    for (double& sp : s.spacing.values) sp = value(sk, true);
    p = places(rng);
    for (Tensor& t : s.direction.values) t = {value(tk, false), value(tk, false), value(tk, false)};
    if (trial % 3 == 0) s.width.values.back() = value(kind(rng), false);  // mixed grids
    Scene scene;
    scene.shapes = {s};
    const std::vector<std::uint8_t> bytes = pack_job(scene, {});
    const std::uint8_t c = bytes[kJobHeaderBytes + kJobRecordHeaderBytes + 8];
    ASSERT_LE(c, 4);
    ++coded[c];
    SCOPED_TRACE(trial);
    expect_job_holds_the_grids(bytes, s);
  }
  for (int c = 0; c < 3; ++c)
    EXPECT_GT(coded[c], 20u) << "f64, uniform, dec32: " << coded[0] << " " << coded[1] << " "
                             << coded[2];
  EXPECT_GT(coded[3], 0u) << "palette8 (a mixed grid of two values)";
}

TEST(Job, UnknownGridCodingsAreRefused) {
  const Scene scene =
      load_scene(std::string(BURIN_SOURCE_DIR) + "/tests/data/firmware/square-50mm.json");
  const std::vector<std::uint8_t> clean = pack_job(scene, {});
  const std::size_t width = kJobHeaderBytes + kJobRecordHeaderBytes + 16;
  auto status_with = [&](std::size_t at, std::uint8_t v) {
    std::vector<std::uint8_t> b = clean;
    b[at] = v;
    Aligned job(with_crc(b));
    JobHeader h;
    return check_job(job.data(), job.size, h);
  };
  ASSERT_EQ(clean[width], std::uint8_t(GridCoding::dec32));
  EXPECT_EQ(status_with(width + 1, 4), JobStatus::ok);
  EXPECT_EQ(status_with(width, 5), JobStatus::bad_record);       // no such coding
  EXPECT_EQ(status_with(width, 3), JobStatus::bad_record);       // a palette of 0 entries
  EXPECT_EQ(status_with(width + 1, 10), JobStatus::bad_record);  // more than 9 decimals
  EXPECT_EQ(status_with(width + 5, 1), JobStatus::bad_record);   // reserved byte
  EXPECT_NE(status_with(width, 0), JobStatus::ok);               // f64 would need twice the bytes
}

TEST(Job, Crc32MatchesTheStandardCheckValue) {
  const char* check = "123456789";  // the CRC-32/ISO-HDLC check input
  EXPECT_EQ(crc32_update(0, reinterpret_cast<const std::uint8_t*>(check), 9), 0xcbf43926u);
}

}  // namespace
}  // namespace burin
