// Acceptance on a constant-field square (spacing 2 mm, several angles): every seeding
// must give spacing ratio mean in [0.97, 1.05], CV <= 0.05, cavities <= 1% (grid and line too,
// with the gap fill of docs/engine.md, "Seeding"; without it they show the paper's Section 8.2
// artifacts).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "metrics.hpp"
#include "shape_builder.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

struct Figures {
  SpacingStats spacing;
  double cavities = 0;
  std::size_t marks = 0, points = 0;
};

Figures measure(const HatchingShape& s, Seeding seeding, double step = 0) {
  const EngineResult r = run_shape(s, seeding, step);
  EXPECT_EQ(r.run.status, EngineStatus::ok) << describe(r.run.status);
  Figures f;
  f.spacing = spacing_ratio(s, r.marks);
  f.cavities = cavity_fraction(s, r.marks);
  f.marks = r.marks.size();
  f.points = total_points(r.marks);
  return f;
}

const char* name(Seeding s) {
  return s == Seeding::grid ? "grid" : s == Seeding::line ? "line" : "neighbour";
}

void print(const char* what, double angle, Seeding seeding, const Figures& f) {
  std::printf(
      "%s angle %5.1f %-9s marks %5zu points %6zu spacing mean %.3f cv %.3f p5 %.3f "
      "p95 %.3f cavities %.4f\n",
      what, angle, name(seeding), f.marks, f.points, f.spacing.mean, f.spacing.cv, f.spacing.p5,
      f.spacing.p95, f.cavities);
}

class ConstantSquare : public ::testing::TestWithParam<double> {};

TEST_P(ConstantSquare, NeighbourSeedingMeetsTheSpacingTargets) {
  const double angle = GetParam();
  const HatchingShape s = square_shape(100, 50, 2.0, 0.4, angle);
  const Figures f = measure(s, Seeding::neighbour);
  print("square", angle, Seeding::neighbour, f);
  EXPECT_GT(f.spacing.samples, 1000u);
  EXPECT_GE(f.spacing.mean, 0.97);
  EXPECT_LE(f.spacing.mean, 1.05);
  EXPECT_LE(f.spacing.cv, 0.05);
  EXPECT_LE(f.cavities, 0.01);
}

// Grid seeds snap to d_sep from the streamlines already placed, so grid and line seeding meet
// the same targets (grid at 45 degrees used to draw every other lattice diagonal: mean 1.414).
TEST_P(ConstantSquare, GridAndLineSeedingMeetTheSpacingTargets) {
  const double angle = GetParam();
  const HatchingShape s = square_shape(100, 50, 2.0, 0.4, angle);
  for (Seeding seeding : {Seeding::grid, Seeding::line}) {
    const Figures f = measure(s, seeding);
    print("square", angle, seeding, f);
    EXPECT_GT(f.spacing.samples, 1000u);
    EXPECT_GE(f.spacing.mean, 0.97) << name(seeding);
    EXPECT_LE(f.spacing.mean, 1.05) << name(seeding);
    EXPECT_LE(f.spacing.cv, 0.05) << name(seeding);
    EXPECT_LE(f.cavities, 0.01) << name(seeding);
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, ConstantSquare, ::testing::Values(0.0, 30.0, 45.0, 90.0, 137.0));

}  // namespace
}  // namespace burin::test

namespace burin::test {
namespace {

// A 100 mm disc with a vortex field, spacing 2 mm (the field @anvaka/streamlines
// reaches CV 0.002 on). The midpoint rule alone spiralled the inner rings outwards (CV 0.021 at
// the default step); curved steps now take RK4, and chords sagging more than 0.02 d_sep get
// their arc's midpoint.
HatchingShape vortex_disc(int res) {
  HatchingShape s = square_shape(100, res, 2.0, 0.4, 0);
  s.mask = {circle({50, 50}, 50, 256)};
  set_directions(s, [](Vec2 p) { return tensor_vec({-(p.y - 50), p.x - 50}); });
  return s;
}

Figures measure_vortex(double step) {
  const Figures f = measure(vortex_disc(50), Seeding::neighbour, step);
  print(step > 0 ? "vortex disc, step 1" : "vortex disc, step 2", 0, Seeding::neighbour, f);
  EXPECT_GT(f.spacing.samples, 1000u);
  EXPECT_GE(f.spacing.mean, 0.97);
  EXPECT_LE(f.spacing.mean, 1.05);
  EXPECT_LE(f.cavities, 0.02);
  return f;
}

TEST(VortexDisc, DefaultStepMeetsTheCvTarget) {
  EXPECT_LE(measure_vortex(0).spacing.cv, 0.01);
}

TEST(VortexDisc, HalfSpacingStepMeetsTheCvTarget) {
  EXPECT_LE(measure_vortex(1.0).spacing.cv, 0.01);
}

// The marks follow their circles: a segment's midpoint lies no further inside the circle
// through its ends than the arc-point tolerance (0.02 d_sep) allows. Plain chords of 2 mm sag
// 0.125 mm at r = 4 mm. Near the centre (turns over 60 degrees a step) no arc is guessed.
TEST(VortexDisc, MarksFollowTheirArcs) {
  const HatchingShape s = vortex_disc(50);
  const EngineResult r = run_shape(s, Seeding::neighbour);
  ASSERT_EQ(r.run.status, EngineStatus::ok);
  const Vec2 c{50, 50};
  double worst = 0;
  std::size_t segments = 0;
  for (const Mark& m : r.marks)
    for (std::size_t i = 1; i < m.points.size(); ++i) {
      const Vec2 a{m.points[i - 1].x, m.points[i - 1].y}, b{m.points[i].x, m.points[i].y};
      const double ra = length(a - c), rb = length(b - c);
      if (std::min(ra, rb) < 3) continue;
      ++segments;
      worst = std::max(worst, 0.5 * (ra + rb) - length((a + b) * 0.5 - c));
    }
  std::printf("vortex disc: %zu segments, largest sag %.4f mm\n", segments, worst);
  EXPECT_GT(segments, 1000u);
  // 0.04 mm tolerance plus what a segment of a traced (not exact) circle adds: RK4's radial
  // error between neighbouring points and the grid's interpolation of the field.
  EXPECT_LE(worst, 0.05);
}

// Straight marks get no arc points: in a parallel field every step but the ends is one step
// long, exactly as traced.
TEST(VortexDisc, ParallelFieldMarksKeepTheirTracedPoints) {
  for (double angle : {30.0, 137.0}) {
    const HatchingShape s = square_shape(100, 50, 2.0, 0.4, angle);
    const EngineResult r = run_shape(s, Seeding::neighbour);
    std::size_t interior = 0, off = 0;
    for (const Mark& m : r.marks)
      for (std::size_t i = 2; i + 1 < m.points.size(); ++i) {
        const Vec2 a{m.points[i - 1].x, m.points[i - 1].y}, b{m.points[i].x, m.points[i].y};
        ++interior;
        if (std::fabs(length(b - a) - 2.0) > 1e-9) ++off;
      }
    EXPECT_GT(interior, 2000u) << angle;
    EXPECT_EQ(off, 0u) << angle << " deg";
  }
}

}  // namespace
}  // namespace burin::test
