// Acceptance of issue 2 on a constant-field square (spacing 2 mm, several angles): the default
// (neighbour) seeding must give spacing ratio mean in [0.97, 1.05], CV <= 0.05, cavities <= 1%.
// grid and line seeding are measured and printed beside it (the paper's Section 8.2 artifacts).
#include <gtest/gtest.h>

#include <cstdio>

#include "metrics.hpp"
#include "shape_builder.hpp"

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

TEST_P(ConstantSquare, GridAndLineSeedingAreMeasured) {
  const double angle = GetParam();
  const HatchingShape s = square_shape(100, 50, 2.0, 0.4, angle);
  for (Seeding seeding : {Seeding::grid, Seeding::line}) {
    const Figures f = measure(s, seeding);
    print("square", angle, seeding, f);
    // Not held to the target (the paper's own artifacts), but the pattern must still be a
    // hatching: no mark closer than d_test on average, nothing left mostly empty.
    EXPECT_GT(f.spacing.mean, 0.75);
    EXPECT_LT(f.cavities, 0.05);
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, ConstantSquare, ::testing::Values(0.0, 30.0, 45.0, 90.0, 137.0));

}  // namespace
}  // namespace burin::test

namespace burin::test {
namespace {

// Issue 13: a 100 mm disc with a vortex field, spacing 2 mm (the field @anvaka/streamlines
// reaches CV 0.002 on). With the default step (= spacing) the chords of tight circles sag
// towards their centre and the spacing CV is 0.02; a step of half the spacing (--step 1) meets
// the target of 0.01.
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

TEST(VortexDisc, HalfSpacingStepMeetsTheCvTarget) {
  EXPECT_LE(measure_vortex(1.0).spacing.cv, 0.01);
}

TEST(VortexDisc, DefaultStepStaysWithinTheMeasuredCv) {
  EXPECT_LE(measure_vortex(0).spacing.cv, 0.025);
}

}  // namespace
}  // namespace burin::test
