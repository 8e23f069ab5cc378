// The segment grid's two widths (docs/firmware.md, "RAM budget: measured sizes"): offsets and ids
// in 16 bits when the capacities fit, else 32. Both must hold the same bins in the same order,
// refuse a capacity below the need alike, and the 16-bit one must take fewer bytes.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "engine/segment_grid.hpp"

namespace burin::test {
namespace {

using core::engine::Carver;
using core::engine::Segment;
using core::engine::SegmentGrid;

constexpr int kCols = 40, kRows = 30;

struct Built {
  std::vector<std::uint8_t> arena;
  SegmentGrid grid;
  std::size_t bytes = 0;
  bool ok = false;
};

void build(Built& b, const std::vector<Segment>& segs, std::size_t entries, std::size_t ids) {
  b.grid.set_geometry(0, 0, 1.25, 1.25, kCols, kRows);
  Carver measure(nullptr, 0);
  b.grid.carve(measure, entries, ids);
  b.bytes = measure.used();
  b.arena.assign(b.bytes, 0);
  Carver carver(b.arena.data(), b.arena.size());
  b.grid.carve(carver, entries, ids);
  ASSERT_FALSE(carver.overflowed());
  b.ok = b.grid.build(segs.data(), segs.size());
}

std::vector<std::uint32_t> bin(const SegmentGrid& g, int c, int r) {
  std::vector<std::uint32_t> ids;
  g.for_bin(c, r, [&](std::uint32_t s) {
    ids.push_back(s);
    return false;
  });
  return ids;
}

TEST(SegmentGrid, SixteenAndThirtyTwoBitGridsHoldTheSameBins) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-3, 53), y(-3, 40);
  std::vector<Segment> segs(100);
  for (Segment& s : segs) s = {{x(rng), y(rng)}, {x(rng), y(rng)}};
  SegmentGrid probe;
  probe.set_geometry(0, 0, 1.25, 1.25, kCols, kRows);
  std::size_t need = 0;
  for (const Segment& s : segs) need += probe.entries_bound(s.a, s.b);
  ASSERT_LT(need, 0xffffu);

  Built narrow, wide;
  build(narrow, segs, need, segs.size());
  build(wide, segs, need, 0x20000);  // more ids than 16 bits hold: the 32-bit layout
  ASSERT_TRUE(narrow.ok);
  ASSERT_TRUE(wide.ok);
  EXPECT_LT(narrow.bytes, wide.bytes * 6 / 10);
  EXPECT_EQ(narrow.grid.entries(), wide.grid.entries());
  EXPECT_GT(narrow.grid.entries(), segs.size());
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      ASSERT_EQ(bin(narrow.grid, c, r), bin(wide.grid, c, r)) << c << " " << r;
      EXPECT_EQ(narrow.grid.bin_empty(c, r), wide.grid.bin_empty(c, r));
    }

  // A capacity below what the segments need: both refuse and stay empty.
  const std::size_t short_by_one = narrow.grid.entries() - 1;
  Built small_narrow, small_wide;
  build(small_narrow, segs, short_by_one, segs.size());
  build(small_wide, segs, short_by_one, 0x20000);
  EXPECT_FALSE(small_narrow.ok);
  EXPECT_FALSE(small_wide.ok);
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      EXPECT_TRUE(small_narrow.grid.bin_empty(c, r));
      EXPECT_TRUE(small_wide.grid.bin_empty(c, r));
    }
}

}  // namespace
}  // namespace burin::test
