// Fills (paper 4.3), multiplication (4.5), crosshatching (4.6), creation (4.1).
#include <gtest/gtest.h>

#include "test_ops_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using test::angle_diff;
using test::grid_shape;
constexpr double kPi = std::numbers::pi;

TEST(Fill, LinearGradientGivesTheExactValuesAtCells) {
  HatchingShape s = grid_shape({0, 0, 100, 50}, 10, 5, 0.5);  // 10 mm cells
  Fill f;
  f.field = FillField::width;
  f.kind = FillKind::linear;
  f.value0 = 1;
  f.value1 = 3;
  f.alpha0 = 0.5;
  f.alpha1 = 1;
  f.start = {20, 0};
  f.end = {80, 0};
  apply_fill(s, f);
  // Cell (4, 2): centre x = 45 -> t = 25/60; before the start / after the end t clamps.
  const double t = 25.0 / 60;
  const double v = 1 + 2 * t, a = 0.5 + 0.5 * t;
  EXPECT_NEAR(s.width.at(4, 2), 0.5 + a * (v - 0.5), 1e-12);
  EXPECT_NEAR(s.width.at(0, 0), 0.5 + 0.5 * (1 - 0.5), 1e-12);  // x = 5: t = 0
  EXPECT_NEAR(s.width.at(9, 4), 3.0, 1e-12);                    // x = 95: t = 1, alpha 1
  EXPECT_NEAR(s.width.at(4, 0), s.width.at(4, 4), 1e-12);       // constant across the gradient
  EXPECT_DOUBLE_EQ(s.spacing.at(4, 2), 2.0);                    // other fields untouched
}

TEST(Fill, RadialGradientDependsOnDistanceFromTheStart) {
  HatchingShape s = grid_shape({0, 0, 100, 50}, 10, 5, 0.5, 2.0);
  Fill f;
  f.field = FillField::spacing;
  f.kind = FillKind::radial;
  f.value0 = 1;
  f.value1 = 4;
  f.start = {45, 25};
  f.end = {85, 25};  // radius 40
  apply_fill(s, f);
  EXPECT_NEAR(s.spacing.at(4, 2), 1.0, 1e-12);                  // the centre cell: t = 0
  EXPECT_NEAR(s.spacing.at(7, 2), 1 + 3 * (30.0 / 40), 1e-12);  // 30 mm right
  EXPECT_NEAR(s.spacing.at(4, 0), 1 + 3 * (20.0 / 40), 1e-12);  // 20 mm up
  EXPECT_NEAR(s.spacing.at(0, 0), 4.0, 1e-12);  // 44.7 mm away: beyond the end, t = 1
}

TEST(Fill, SimpleFillMixesByAlpha) {
  HatchingShape s = grid_shape({0, 0, 10, 10}, 2, 2, 1.0);
  Fill f;
  f.value0 = f.value1 = 3;
  f.alpha0 = f.alpha1 = 0.25;
  apply_fill(s, f);
  for (double w : s.width.values) EXPECT_NEAR(w, 1.5, 1e-12);
}

TEST(Fill, DirectionFillsFollowTheStroke) {
  HatchingShape s = grid_shape({0, 0, 100, 100}, 10, 10);
  Fill f;
  f.field = FillField::direction;
  f.stroke = {{0, 0}, {50, 10}, {30, 40}};
  apply_fill(s, f);  // simple: endpoint to endpoint, alpha 1
  for (const Tensor& t : s.direction.values)
    EXPECT_NEAR(angle_diff(tensor_angle(t), std::atan2(40, 30)), 0, 1e-12);

  f.kind = FillKind::radial;
  f.stroke = {{55, 55}, {95, 55}};
  f.start = {55, 55};
  f.end = {95, 55};
  for (RadialMode mode : {RadialMode::source, RadialMode::vortex}) {
    f.mode = mode;
    apply_fill(s, f);
    for (int r = 0; r < 10; ++r)
      for (int c = 0; c < 10; ++c) {
        const Vec2 v = s.cell_centre(c, r) - Vec2{55, 55};
        if (length(v) < 1e-9) continue;  // the centre keeps its old value
        const double expected = std::atan2(v.y, v.x) + (mode == RadialMode::vortex ? kPi / 2 : 0);
        EXPECT_NEAR(angle_diff(tensor_angle(s.direction.at(c, r)), expected), 0, 1e-9);
      }
  }
}

TEST(Fill, LinearDirectionFillBlendsEndpointTangentTensors) {
  HatchingShape s = grid_shape({0, 0, 100, 10}, 10, 1);
  Fill f;
  f.field = FillField::direction;
  f.kind = FillKind::linear;
  f.stroke = {{0, 5}, {10, 5}, {90, 5}, {100, 15}};  // tangents: 0 deg, then 45 deg
  f.start = {0, 5};
  f.end = {100, 5};
  apply_fill(s, f);
  const Tensor a = tensor_of({1, 0}), b = tensor_of({1, 1});
  for (int c = 0; c < 10; ++c) {
    const double t = (10.0 * c + 5) / 100;
    EXPECT_NEAR(s.direction.at(c, 0).xx, a.xx + t * (b.xx - a.xx), 1e-12);
    EXPECT_NEAR(s.direction.at(c, 0).xy, a.xy + t * (b.xy - a.xy), 1e-12);
  }
}

TEST(Crosshatch, CopiesAreRotatedClockwiseByIAlphaOverN) {
  HatchingShape s = grid_shape({0, 0, 60, 40}, 12, 8);
  Fill f;  // a varied direction field
  f.field = FillField::direction;
  f.kind = FillKind::radial;
  f.stroke = {{21, 17}, {50, 30}};
  f.start = f.stroke.front();
  f.end = f.stroke.back();
  apply_fill(s, f);
  const double alpha = 50 * kPi / 180;
  const auto copies = crosshatch_copies(s, alpha, 3);
  ASSERT_EQ(copies.size(), 3u);
  for (int i = 1; i <= 3; ++i) {
    const HatchingShape& c = copies[std::size_t(i - 1)];
    EXPECT_EQ(c.name, "s#" + std::to_string(i));
    for (std::size_t k = 0; k < s.direction.size(); ++k)
      EXPECT_NEAR(
          angle_diff(tensor_angle(c.direction.values[k]), tensor_angle(s.direction.values[k])),
          angle_diff(i * alpha / 3, 0), 1e-9);
  }
  // Clockwise on the page (y down): east turns towards south, i.e. +y.
  const Tensor t = rotate_tensor(tensor_of({1, 0}), 0.3);
  EXPECT_GT(t.xy, 0);
}

TEST(Multiply, WidthSpacingAndDensity) {
  HatchingShape s = grid_shape({0, 0, 10, 10}, 2, 2, 0.4, 2.0);
  multiply_field(s.width, 2.5);
  EXPECT_NEAR(s.width.values[3], 1.0, 1e-12);
  EXPECT_NEAR(s.spacing.values[3], 2.0, 1e-12);
}

TEST(Create, FromStrokesInterpolatesWidthAndDirectionBetweenTheStrokes) {
  HatchingShape s;
  GridChoice g;
  g.cols = 20;
  g.rows = 10;
  // Two horizontal strokes spanning the box: top and bottom rows are constrained.
  create_from_strokes(s, {{0, 0}, {100, 0}}, {{0, 50}, {100, 50}}, 1.5, 0.2, 1.0, g, 210, 297);
  EXPECT_EQ(s.cols, 20);
  EXPECT_DOUBLE_EQ(s.bbox.y1, 50);
  EXPECT_NEAR(s.width.at(10, 0), 0.2, 1e-9);
  EXPECT_NEAR(s.width.at(10, 9), 1.0, 1e-9);
  // Between constraints on rows 0 and 9 the harmonic solution is linear in the row.
  for (int r = 0; r < 10; ++r) EXPECT_NEAR(s.width.at(7, r), 0.2 + 0.8 * r / 9.0, 1e-9);
  for (double sp : s.spacing.values) EXPECT_DOUBLE_EQ(sp, 1.5);
  for (const Tensor& t : s.direction.values) EXPECT_NEAR(tensor_angle(t), 0, 1e-9);
  ASSERT_EQ(s.mask.size(), 1u);
  EXPECT_EQ(s.mask[0].size(), 4u);
}

TEST(Create, FromCurveUsesTheCurveAsMaskAndUniformFields) {
  HatchingShape s;
  GridChoice g;
  create_from_curve(s, test::circle({100, 100}, 50, 64), 2.0, 0.3, g, 200, 200);
  EXPECT_EQ(s.cols, 25);  // 100 mm of a 200 mm canvas at 50 cells per canvas
  EXPECT_EQ(s.mask.size(), 1u);
  for (const Tensor& t : s.direction.values) EXPECT_NEAR(tensor_angle(t), kPi / 4, 1e-12);
}

}  // namespace
}  // namespace burin
