#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "burin/gcode/passes.hpp"
#include "random_paths.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

// Distance from v to the mark's spine minus half the local width: > 0 means outside.
double outside_outline(const Mark& m, Vec2 v) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < m.points.size(); ++i) {
    const Vec2 a{m.points[i].x, m.points[i].y}, b{m.points[i + 1].x, m.points[i + 1].y};
    const Vec2 d = b - a;
    const double t = std::clamp(dot(v - a, d) / dot(d, d), 0.0, 1.0);
    const double w = m.points[i].width + (m.points[i + 1].width - m.points[i].width) * t;
    best = std::min(best, distance(v, a + d * t) - w / 2);
  }
  return best;
}

bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return d1 * d2 < 0 && d3 * d4 < 0;
}

std::size_t self_intersections(const Polyline& p) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    for (std::size_t j = i + 2; j + 1 < p.size(); ++j)
      if (segments_cross(p[i], p[i + 1], p[j], p[j + 1])) ++n;
  return n;
}

// How many passes cross the vertical line x = at (the mark runs along x).
int passes_across(const std::vector<std::pair<int, Polyline>>& pieces, double at) {
  int n = 0;
  for (const auto& [pass, p] : pieces)
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const double lo = std::min(p[i].x, p[i + 1].x), hi = std::max(p[i].x, p[i + 1].x);
      if (lo <= at && at < hi) ++n;
    }
  return n;
}

TEST(Passes, CountAndOffsetsCoverTheWidth) {
  EXPECT_EQ(pass_count(1.2, 0.3, 0), 4);
  EXPECT_EQ(pass_count(0.2, 0.3, 0), 1);
  EXPECT_EQ(pass_count(1.2, 0.3, 1), 1);
  EXPECT_EQ(pass_count(1.2, 0.3, 7), 7);
  // The outer passes' ink edges touch the mark's edges at the widest point.
  EXPECT_NEAR(pass_offset(0, 4, 1.2, 0.3) - 0.15, -0.6, 1e-12);
  EXPECT_NEAR(pass_offset(3, 4, 1.2, 0.3) + 0.15, 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(pass_offset(1, 3, 1.2, 0.3), 0);
}

TEST(Passes, NeverLeaveTheOutlineAndThinOutTowardTheTips) {
  const double nib = 0.3;
  const Mark m = test::tapered_mark({10, 10}, {60, 10}, 1.5, 201, 0, 2.0);
  const auto paths = mark_passes(m, nib, 0);
  const auto pieces = mark_pass_pieces(m, nib, 0);
  ASSERT_FALSE(paths.empty());
  for (const Polyline& p : paths)
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
      for (int k = 0; k <= 4; ++k)
        EXPECT_LE(outside_outline(m, p[i] + (p[i + 1] - p[i]) * (k / 4.0)), nib / 2 + 1e-9);
  // Count passes at stations from the tip to the middle: never more toward the tip.
  int previous = 0;
  std::vector<int> counts;
  for (double x = 10.2; x <= 35; x += 1.0) {
    const int c = passes_across(pieces, x);
    counts.push_back(c);
    EXPECT_GE(c, previous) << "at x = " << x;
    previous = c;
  }
  EXPECT_EQ(counts.back(), pass_count(1.5, nib, 0));
  EXPECT_EQ(counts.front(), 1);
}

TEST(Passes, ChainIntoOneSerpentinePenDownPath) {
  const Mark m = test::tapered_mark({0, 0}, {40, 5}, 2.0, 120, 3.0);
  const auto paths = mark_passes(m, 0.4, 0);
  EXPECT_EQ(paths.size(), 1u) << "a thick tapered mark should cost one pen lift";
}

// A mark that has no width along a stretch in its middle (a tone layer leaving the cells that
// need it and coming back) is drawn as two pen-down paths: the pen lifts over the gap, it does
// not draw a nib along the spine there (docs/planning.md, "Serpentine").
TEST(Passes, LiftOverAStretchWithoutWidth) {
  for (double w : {0.3, 1.0}) {  // one pass, and several
    Mark m;
    for (int i = 0; i <= 40; ++i) m.points.push_back({double(i), 0, i < 10 || i > 30 ? w : 0.0});
    const auto paths = mark_passes(m, 0.3, 0);
    ASSERT_GE(paths.size(), 2u) << w;
    for (const Polyline& p : paths)
      for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        const double mid = 0.5 * (p[i].x + p[i + 1].x);
        EXPECT_FALSE(mid > 10.75 && mid < 30.25) << "pen down over the gap at x = " << mid;
      }
  }
}

TEST(Passes, FixedSinglePassFollowsTheSpine) {
  const Mark m = test::tapered_mark({0, 0}, {40, 0}, 2.0, 50);
  const auto paths = mark_passes(m, 0.4, 1);
  ASSERT_EQ(paths.size(), 1u);
  for (Vec2 v : paths[0]) EXPECT_NEAR(v.y, 0, 1e-12);
}

TEST(Passes, OffsetsStayFreeOfLoopsAtTightCurvature) {
  // A hairpin of radius 1 mm offset by 1.6 mm on the inside would loop without the clamp.
  Polyline spine;
  for (int i = 0; i <= 60; ++i) {
    const double a = 3.141592653589793 * i / 60;
    spine.push_back({std::cos(a), std::sin(a)});
  }
  spine.insert(spine.begin(), Vec2{1, -5});
  spine.push_back({-1, -5});
  for (double o : {1.6, -1.6, 0.9, 3.0}) {
    const Polyline q = offset_polyline(spine, std::vector<double>(spine.size(), o));
    EXPECT_EQ(self_intersections(q), 0u) << "offset " << o;
  }
  // And whole marks around the hairpin stay loop-free, pass by pass.
  Mark m;
  for (Vec2 v : spine) m.points.push_back({v.x, v.y, 2.4});
  for (const Polyline& p : mark_passes(m, 0.3, 0)) EXPECT_EQ(self_intersections(p), 0u);
}

TEST(Passes, DegenerateMarks) {
  Mark dot;
  dot.points = {{5, 5, 0.5}};
  auto paths = mark_passes(dot, 0.3, 0);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].size(), 1u);
  Mark empty;
  EXPECT_TRUE(mark_passes(empty, 0.3, 0).empty());
  Mark flat;  // no width data at all: the spine is drawn
  flat.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  paths = mark_passes(flat, 0.3, 0);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].size(), 3u);
}

TEST(Simplify, KeepsEveryPointWithinTolerance) {
  Polyline p;
  for (int i = 0; i <= 400; ++i) p.push_back({i * 0.1, std::sin(i * 0.05) * 3});
  const Polyline original = p;
  simplify_polyline(p, nullptr, 0.02);
  EXPECT_LT(p.size(), original.size() / 3);
  EXPECT_EQ(p.front(), original.front());
  EXPECT_EQ(p.back(), original.back());
  for (Vec2 v : original) {
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const Vec2 d = p[i + 1] - p[i];
      const double t = std::clamp(dot(v - p[i], d) / dot(d, d), 0.0, 1.0);
      best = std::min(best, distance(v, p[i] + d * t));
    }
    EXPECT_LE(best, 0.02 + 1e-12);
  }
  Polyline line{{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  simplify_polyline(line, nullptr, 0.02);
  EXPECT_EQ(line.size(), 2u);
}

}  // namespace
}  // namespace burin::gcode
