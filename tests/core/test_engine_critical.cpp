// Critical points of the direction field and closed loops (docs/engine.md, "Critical points and
// loops"): a field with a centre, a source and a saddle; around each, no mark-free disc wider
// than 2 d_sep and the ink no denser than Jobard-Lefer's d_test allows; no mark overlapping
// itself; loops around a centre closed end to start, without a gap or an overlap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "burin/core/marks_io.hpp"
#include "burin/core/scene_io.hpp"

#include "metrics.hpp"
#include "shape_builder.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

constexpr double kSpacing = 2.0;
const Vec2 kCentre{30, 50}, kSource{70, 50}, kSaddle{50, 30};

// A vortex about kCentre plus a source at kSource, both falling off as 1/r: their sum vanishes
// at kSaddle (equidistant from both, where the vortex's tangent opposes the source's ray).
Vec2 three_point_field(Vec2 p) {
  const Vec2 a = p - kCentre, b = p - kSource;
  const double ra = dot(a, a), rb = dot(b, b);
  return Vec2{-a.y, a.x} * (1 / ra) + b * (1 / rb);
}

HatchingShape three_point_square() {
  HatchingShape s = square_shape(100, 50, kSpacing, 0.4, 0);
  set_directions(s, [](Vec2 p) { return tensor_vec(three_point_field(p)); });
  return s;
}

HatchingShape vortex_square() {
  HatchingShape s = square_shape(100, 50, kSpacing, 0.4, 0);
  set_directions(s, [](Vec2 p) { return tensor_vec({-(p.y - 50), p.x - 50}); });
  return s;
}

const char* name(Seeding s) {
  return s == Seeding::grid ? "grid" : s == Seeding::line ? "line" : "neighbour";
}

// Ink in the disc of `radius` about c (length x width, each segment cut in 16), over what even
// hatching of the field's width and spacing puts there: 1 = the tone everywhere else, above it
// overdrawn. (Width, not length: the tapered tips of converging marks carry little ink.)
double ink_in_disc(const std::vector<Mark>& marks, Vec2 c, double radius, double width) {
  double ink = 0;
  for (const Mark& m : marks)
    for (std::size_t i = 1; i < m.points.size(); ++i) {
      const MarkPoint& a = m.points[i - 1];
      const MarkPoint& b = m.points[i];
      const double len = distance(Vec2{a.x, a.y}, Vec2{b.x, b.y});
      constexpr int kPieces = 16;
      for (int k = 0; k < kPieces; ++k) {
        const double t = (k + 0.5) / kPieces;
        const Vec2 p{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
        if (distance(p, c) <= radius) ink += len / kPieces * (a.width + (b.width - a.width) * t);
      }
    }
  return ink / (std::numbers::pi * radius * radius * width / kSpacing);
}

// Marks that nearly close (ends within d_sep, longer than 4 d_sep) but are not closed: their
// gap, the largest of them, and how many ends of closed marks are thinner than the field's width.
struct Loops {
  std::size_t closed = 0, open_near = 0, thin_closed_ends = 0;
  double largest_gap = 0;
};
// A mark ending on the mask edge was cut there, not closed.
Loops loops(const HatchingShape& s, const std::vector<Mark>& marks, double width) {
  Loops l;
  for (const Mark& m : marks) {
    if (m.points.size() < 3) continue;
    const Vec2 a{m.points.front().x, m.points.front().y}, b{m.points.back().x, m.points.back().y};
    if (distance_to_mask_edges(s, a) < 0.05 || distance_to_mask_edges(s, b) < 0.05) continue;
    double len = 0;
    for (std::size_t i = 1; i < m.points.size(); ++i)
      len +=
          distance(Vec2{m.points[i - 1].x, m.points[i - 1].y}, Vec2{m.points[i].x, m.points[i].y});
    const double gap = distance(a, b);
    if (len <= 4 * kSpacing || gap > kSpacing) continue;
    if (gap < 1e-6) {
      ++l.closed;
      for (const MarkPoint& e : {m.points.front(), m.points.back()})
        if (e.width < 0.95 * width) ++l.thin_closed_ends;
    } else {
      ++l.open_near;
      l.largest_gap = std::max(l.largest_gap, gap);
    }
  }
  return l;
}

struct Figures {
  std::size_t marks = 0, critical_points = 0;
  SpacingStats outside;         // spacing ratio outside the 2 d_sep discs
  double empty[3] = {0, 0, 0};  // largest empty disc within 2 d_sep of each, / d_sep
  // Ink within 2.5 d_sep of each / even hatching's (half a spacing beyond the disc, so that a
  // ring on its edge is not in or out by rounding: rings d_sep apart give 0.96 there).
  double ink[3] = {0, 0, 0};
  std::size_t overlapping = 0;  // marks whose ink overlaps itself
  std::size_t within_test = 0;  // marks coming back within d_sep/2 of themselves
  Loops loops;
};

Figures measure(const HatchingShape& s, const std::vector<Mark>& marks, const Vec2* points,
                int count) {
  const double disc = 2 * kSpacing;
  Figures f;
  f.marks = marks.size();
  f.outside = spacing_ratio(s, marks, [&](Vec2 p) {
    for (int i = 0; i < count; ++i)
      if (distance(p, points[i]) <= disc) return false;
    return true;
  });
  for (int i = 0; i < count; ++i) {
    f.empty[i] = largest_empty_disc(s, marks, points[i], disc) / kSpacing;
    f.ink[i] = ink_in_disc(marks, points[i], 1.25 * disc, 0.4);
  }
  f.overlapping = self_overlapping_marks(s, marks);
  f.within_test = self_overlapping_marks(s, marks, true);
  f.loops = loops(s, marks, 0.4);
  return f;
}

void print(const char* what, Seeding seeding, const Figures& f, int count) {
  std::printf("%s %-9s marks %zu, cv outside the discs %.3f (mean %.3f), empty disc / d_sep", what,
              name(seeding), f.marks, f.outside.cv, f.outside.mean);
  for (int i = 0; i < count; ++i) std::printf(" %.3f", f.empty[i]);
  std::printf(", ink in the discs");
  for (int i = 0; i < count; ++i) std::printf(" %.3f", f.ink[i]);
  std::printf(
      ", self-overlapping %zu (within d_test %zu), loops closed %zu (thin ends %zu), "
      "nearly closed %zu (largest gap %.3f mm)\n",
      f.overlapping, f.within_test, f.loops.closed, f.loops.thin_closed_ends, f.loops.open_near,
      f.loops.largest_gap);
}

const Seeding kSeedings[] = {Seeding::neighbour, Seeding::grid, Seeding::line};

// The scene the firmware hatches too (configs/scenes/critical-points.json, generate.py): the
// same field as three_point_square, its tensors rounded to 6 digits.
HatchingShape scene_shape() {
  const Scene scene =
      load_scene(std::string(BURIN_SOURCE_DIR) + "/configs/scenes/critical-points.json");
  return scene.shapes.at(0);
}

// Around each of the three points: no mark-free disc wider than 2 d_sep (radius <= d_sep, what
// Jobard-Lefer's seed test leaves anywhere: a gap of 2 d_sep takes a seed), no more than 1.25 x
// the ink of even hatching there (not overdrawn), no mark overlapping itself.
TEST(CriticalPoints, ThreePointFieldNeitherEmptyNorOverdrawn) {
  const Vec2 points[3] = {kCentre, kSource, kSaddle};
  for (const HatchingShape& s : {three_point_square(), scene_shape()})
    for (Seeding seeding : kSeedings) {
      const EngineResult r = run_shape(s, seeding);
      ASSERT_EQ(r.run.status, EngineStatus::ok);
      const Figures f = measure(s, r.marks, points, 3);
      print("three points", seeding, f, 3);
      EXPECT_EQ(r.run.critical_points, 3u) << name(seeding);
      for (int i = 0; i < 3; ++i) {
        EXPECT_LE(f.empty[i], 1.0) << name(seeding) << " point " << i;
        EXPECT_LE(f.ink[i], 1.25) << name(seeding) << " point " << i;
      }
      EXPECT_EQ(f.overlapping, 0u) << name(seeding);
      EXPECT_GE(f.loops.closed, 5u) << name(seeding);
      EXPECT_EQ(f.loops.thin_closed_ends, 0u) << name(seeding);
    }
}

// Streamlines that close on themselves close exactly: around a centre every nearly closed mark
// is closed (last point = first, full width at both), none overlaps itself, and the concentric
// marks keep the vortex disc's spacing (CV <= 0.02 outside the 2 d_sep disc).
TEST(CriticalPoints, LoopsAroundACentreCloseWithoutGapOrOverlap) {
  const HatchingShape s = vortex_square();
  const Vec2 centre{50, 50};
  for (Seeding seeding : kSeedings) {
    const EngineResult r = run_shape(s, seeding);
    ASSERT_EQ(r.run.status, EngineStatus::ok);
    const Figures f = measure(s, r.marks, &centre, 1);
    print("vortex square", seeding, f, 1);
    EXPECT_EQ(r.run.critical_points, 1u) << name(seeding);
    EXPECT_GT(f.outside.samples, 1000u);
    EXPECT_LE(f.outside.cv, 0.02) << name(seeding);
    EXPECT_LE(f.empty[0], 1.0) << name(seeding);
    EXPECT_GE(f.loops.closed, 20u) << name(seeding);
    EXPECT_EQ(f.loops.open_near, 0u) << name(seeding);
    EXPECT_EQ(f.loops.thin_closed_ends, 0u) << name(seeding);
    EXPECT_EQ(f.overlapping, 0u) << name(seeding);
    EXPECT_EQ(f.within_test, 0u) << name(seeding);
  }
}

// Fields without critical points take no new path: nothing is found in a constant or a gently
// curving field.
TEST(CriticalPoints, NoneInFieldsWithoutThem) {
  HatchingShape s = square_shape(100, 50, kSpacing, 0.4, 30);
  EXPECT_EQ(run_shape(s).run.critical_points, 0u);
  set_directions(s, [](Vec2 p) { return tensor_deg(20 + 0.6 * p.x + 0.3 * p.y); });
  EXPECT_EQ(run_shape(s).run.critical_points, 0u);
}

// The baseline figures for docs/engine.md: marks written by another binary (BURIN_CRITICAL_MARKS,
// `burin hatch configs/scenes/critical-points.json -o marks.json`), measured the same way;
// skipped without it.
TEST(CriticalPoints, MeasureMarksFromAFile) {
  const char* path = std::getenv("BURIN_CRITICAL_MARKS");
  if (path == nullptr) GTEST_SKIP() << "BURIN_CRITICAL_MARKS not set";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<Mark> marks = parse_marks_json(text.str(), path);
  const Vec2 points[3] = {kCentre, kSource, kSaddle};
  // Another scene (BURIN_CRITICAL_SCENE): its first shape, loops and overlaps only.
  if (const char* other = std::getenv("BURIN_CRITICAL_SCENE")) {
    const Scene scene = load_scene(other);
    print("from file", Seeding::neighbour, measure(scene.shapes.at(0), marks, points, 0), 0);
    return;
  }
  print("from file", Seeding::neighbour, measure(scene_shape(), marks, points, 3), 3);
}

}  // namespace
}  // namespace burin::test
