// Barriers that do not stop streamlines but split chosen fields (paper Section 8: "streamlines
// did not terminate at them but abruptly changed their widths instead"), and tapered ends at
// barriers that stop them (7.1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "metrics.hpp"
#include "shape_builder.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

double side_of(Vec2 a, Vec2 b, Vec2 p) {
  return cross(b - a, p - a);
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
  const Vec2 q = a + d * t;
  return std::hypot(p.x - q.x, p.y - q.y);
}

// The mark's point and width at arc length s from its start (clamped to the mark).
MarkPoint at_length(const Mark& m, double s) {
  for (std::size_t i = 1; i < m.points.size(); ++i) {
    const MarkPoint& a = m.points[i - 1];
    const MarkPoint& b = m.points[i];
    const double l = std::hypot(b.x - a.x, b.y - a.y);
    if (s <= l && l > 0) {
      const double t = s / l;
      return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.width + (b.width - a.width) * t};
    }
    s -= l;
  }
  return m.points.back();
}

// Arc length from the mark's start to where it first crosses a->b, or -1.
double crossing_length(const Mark& m, Vec2 a, Vec2 b) {
  double s = 0;
  for (std::size_t i = 1; i < m.points.size(); ++i) {
    const Vec2 p{m.points[i - 1].x, m.points[i - 1].y}, q{m.points[i].x, m.points[i].y};
    const Vec2 r = q - p, e = b - a;
    const double den = cross(r, e);
    if (den != 0) {
      const double t = cross(a - p, e) / den, u = cross(a - p, r) / den;
      if (t >= 0 && t <= 1 && u >= 0 && u <= 1) return s + t * std::hypot(r.x, r.y);
    }
    s += std::hypot(r.x, r.y);
  }
  return -1;
}

double mark_length(const Mark& m) {
  double s = 0;
  for (std::size_t i = 1; i < m.points.size(); ++i)
    s += std::hypot(m.points[i].x - m.points[i - 1].x, m.points[i].y - m.points[i - 1].y);
  return s;
}

// A 100 mm square, cells 2 mm, spacing 2, marks at 15 degrees; a slanted barrier inside it,
// the width 0.3 mm on its left and 0.9 mm on its right (cell centres decide).
constexpr Vec2 kA{45, 10}, kB{57, 90};
constexpr double kLeft = 0.3, kRight = 0.9, kSpacing = 2;

HatchingShape split_square(std::uint8_t flags) {
  HatchingShape s = square_shape(100, 50, kSpacing, kLeft, 15);
  set_width(s, [](Vec2 c) { return side_of(kA, kB, c) < 0 ? kLeft : kRight; });
  s.barriers = {{kA, kB}};
  s.barrier_roles = {BarrierRole{}};
  s.barrier_roles[0].flags = flags;
  return s;
}

std::size_t ends_near_barrier(const std::vector<Mark>& marks, double within) {
  std::size_t n = 0;
  for (const Mark& m : marks)
    for (const MarkPoint& e : {m.points.front(), m.points.back()})
      n += segment_distance({e.x, e.y}, kA, kB) <= within ? 1 : 0;
  return n;
}

TEST(BarrierRoles, MarksCrossAWidthOnlyBarrierAndTheirWidthJumps) {
  for (Seeding seeding : {Seeding::neighbour, Seeding::grid, Seeding::line}) {
    const HatchingShape s = split_square(kSplitsWidth);
    const EngineResult r = run_shape(s, seeding);
    ASSERT_EQ(r.run.status, EngineStatus::ok);
    EXPECT_EQ(ends_near_barrier(r.marks, kSpacing / 2), 0u) << int(seeding);
    // One cell (2 mm) along the mark on each side of the crossing: that side's width.
    const double cell = s.cell_w();
    std::size_t crossing = 0, off = 0;
    double worst = 0;
    for (const Mark& m : r.marks) {
      const double c = crossing_length(m, kA, kB);
      if (c < 0 || c < cell || c + cell > mark_length(m)) continue;
      ++crossing;
      for (double s_along : {c - cell, c + cell}) {
        const MarkPoint p = at_length(m, s_along);
        const double want = side_of(kA, kB, {p.x, p.y}) < 0 ? kLeft : kRight;
        const double err = std::fabs(p.width - want) / want;
        worst = std::max(worst, err);
        off += err > 0.05 ? 1 : 0;
      }
    }
    std::printf("seeding %d: %zu marks, %zu cross the width barrier, worst width error %.4f\n",
                int(seeding), r.marks.size(), crossing, worst);
    EXPECT_GE(crossing, 30u);
    EXPECT_EQ(off, 0u) << int(seeding);
    EXPECT_EQ(points_outside_mask(s, r.marks), 0u);
  }
}

// The same barrier as the paper's: marks end at it, and the width ramps over the step where
// it is not split (the measurements above are not met by accident).
TEST(BarrierRoles, AnOrdinaryBarrierStopsTheMarksAWidthOnlyOneLetsThrough) {
  const EngineResult stopped = run_shape(split_square(kOrdinaryBarrier));
  EXPECT_GT(ends_near_barrier(stopped.marks, kSpacing / 2), 40u);
  // Not splitting the width: the sample one cell from the barrier blends both sides.
  HatchingShape s = split_square(kSplitsSpacing);
  const EngineResult r = run_shape(s);
  std::size_t off = 0;
  for (const Mark& m : r.marks) {
    const double c = crossing_length(m, kA, kB);
    if (c < 0) continue;
    const MarkPoint p = at_length(m, c + 0.5);
    const double want = side_of(kA, kB, {p.x, p.y}) < 0 ? kLeft : kRight;
    off += std::fabs(p.width - want) / want > 0.05 ? 1 : 0;
  }
  EXPECT_GT(off, 10u);
}

TEST(BarrierRoles, MarksEndingOnATaperingBarrierTaper) {
  // Marks at 15 degrees end on the barrier from both sides; width 0.5 everywhere.
  HatchingShape s = square_shape(100, 50, kSpacing, 0.5, 15);
  s.barriers = {{kA, kB}};
  s.barrier_roles = {BarrierRole{}};
  s.barrier_roles[0].taper = 3;
  for (Seeding seeding : {Seeding::neighbour, Seeding::grid}) {
    const EngineResult r = run_shape(s, seeding);
    ASSERT_EQ(r.run.status, EngineStatus::ok);
    std::size_t ending = 0, thin = 0;
    for (const Mark& m : r.marks) {
      const double len = mark_length(m);
      for (int end = 0; end < 2; ++end) {
        const MarkPoint e = end == 0 ? m.points.front() : m.points.back();
        if (segment_distance({e.x, e.y}, kA, kB) > 0.1 * kSpacing || len < 1) continue;
        ++ending;
        double widest = 0;
        for (double t = 0; t <= 1.0; t += 0.05)
          widest = std::max(widest, at_length(m, end == 0 ? t : len - t).width);
        thin += widest <= 0.5 * 0.5 ? 1 : 0;
      }
    }
    std::printf("seeding %d: %zu mark ends on the tapering barrier, %zu thin over 1 mm\n",
                int(seeding), ending, thin);
    ASSERT_GE(ending, 40u);
    EXPECT_GE(double(thin), 0.95 * double(ending));
  }
  // Without the taper most of them end at full width (what the test measures is the taper).
  s.barrier_roles[0].taper = 0;
  const EngineResult plain = run_shape(s);
  std::size_t wide = 0;
  for (const Mark& m : plain.marks)
    for (const MarkPoint& e : {m.points.front(), m.points.back()})
      wide += segment_distance({e.x, e.y}, kA, kB) <= 0.1 * kSpacing && e.width > 0.25 ? 1 : 0;
  EXPECT_GT(wide, 20u);
}

TEST(BarrierRoles, ExplicitOrdinaryRolesChangeNothing) {
  HatchingShape s = split_square(kOrdinaryBarrier);
  const EngineResult with_roles = run_shape(s);
  s.barrier_roles.clear();
  const EngineResult without = run_shape(s);
  EXPECT_EQ(with_roles.bytes, without.bytes);
  ASSERT_EQ(with_roles.marks.size(), without.marks.size());
  for (std::size_t i = 0; i < without.marks.size(); ++i) {
    ASSERT_EQ(with_roles.marks[i].points.size(), without.marks[i].points.size()) << i;
    for (std::size_t k = 0; k < without.marks[i].points.size(); ++k) {
      const MarkPoint &a = with_roles.marks[i].points[k], &b = without.marks[i].points[k];
      EXPECT_TRUE(a.x == b.x && a.y == b.y && a.width == b.width) << i << " " << k;
    }
  }
}

}  // namespace
}  // namespace burin::test
