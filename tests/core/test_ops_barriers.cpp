// Blend strokes (paper 5.1) and multi-dir (5.2): effects stop at barriers.
#include <gtest/gtest.h>

#include "burin/core/fields.hpp"
#include "test_ops_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using test::grid_shape;

// Side of the line a-b a point is on (sign of the cross product).
double side(Vec2 a, Vec2 b, Vec2 p) {
  return cross(b - a, p - a);
}

TEST(Blend, CellsBeyondAFullySeparatingBarrierAreUnchanged) {
  for (FillField field : {FillField::width, FillField::direction}) {
    HatchingShape s = grid_shape({0, 0, 80, 40}, 40, 20, 0.5, 2.0, tensor_of({1, 0}));
    const Vec2 a{35, -1}, b{55, 41};  // diagonal, from above the box to below it
    s.barriers = {{a, b}};
    const HatchingShape before = s;
    Blend bl;
    bl.field = field;
    bl.stroke = {{20, 2}, {25, 38}};
    bl.radius = 60;  // would reach every cell without the barrier
    bl.value0 = bl.value1 = 1.5;
    apply_blend(s, bl);
    const auto dead = compute_dead_cells(s);
    int beyond = 0, changed_near = 0;
    for (int r = 0; r < s.rows; ++r)
      for (int c = 0; c < s.cols; ++c) {
        const std::size_t i = std::size_t(r * s.cols + c);
        const bool changed = s.width.values[i] != before.width.values[i] ||
                             !(s.direction.values[i] == before.direction.values[i]);
        if (dead[i]) {
          EXPECT_FALSE(changed) << "dead cell " << c << "," << r;
        } else if (side(a, b, s.cell_centre(c, r)) * side(a, b, {20, 20}) < 0) {
          ++beyond;
          EXPECT_FALSE(changed) << "beyond the barrier: " << c << "," << r;
        } else if (changed) {
          ++changed_near;
        }
      }
    EXPECT_GT(beyond, 200);
    EXPECT_GT(changed_near, 200);  // the blend did act on the stroke's side

    // Without the barrier the same blend does reach across.
    HatchingShape open = before;
    open.barriers.clear();
    apply_blend(open, bl);
    EXPECT_NE(open.width.at(35, 10) + open.direction.at(35, 10).xy,
              before.width.at(35, 10) + before.direction.at(35, 10).xy);
  }
}

TEST(Blend, FalloffIsOneAtTheStrokeAndZeroAtTheRadius) {
  EXPECT_DOUBLE_EQ(blend_falloff(0, 5), 1);
  EXPECT_DOUBLE_EQ(blend_falloff(5, 5), 0);
  EXPECT_DOUBLE_EQ(blend_falloff(9, 5), 0);
  EXPECT_NEAR(blend_falloff(2.5, 5), 0.5, 1e-12);
}

TEST(Blend, SpacingAlongTheStrokeInterpolatesTheTwoValues) {
  HatchingShape s = grid_shape({0, 0, 100, 20}, 50, 10, 0.5, 3.0);
  Blend bl;
  bl.field = FillField::spacing;
  bl.stroke = {{0, 10.5}, {100, 10.5}};
  bl.radius = 0.5;  // only the stroke's own cells
  bl.value0 = 1;
  bl.value1 = 2;
  apply_blend(s, bl);
  EXPECT_NEAR(s.spacing.at(0, 5), 1.0, 0.02);
  EXPECT_NEAR(s.spacing.at(25, 5), 1.5, 0.02);
  EXPECT_NEAR(s.spacing.at(49, 5), 2.0, 0.02);
  EXPECT_DOUBLE_EQ(s.spacing.at(25, 0), 3.0);  // beyond the radius
}

TEST(DistanceTransforms, TwoPassAndDijkstraAgreeOnAxisDistances) {
  std::vector<std::uint8_t> seeds(30 * 20, 0), dead(30 * 20, 0);
  seeds[std::size_t(5 * 30 + 3)] = 1;
  const auto tp = distance_two_pass(30, 20, 2.0, 1.0, seeds);
  const auto dj = distance_dijkstra(30, 20, 2.0, 1.0, seeds, dead);
  EXPECT_DOUBLE_EQ(tp[5 * 30 + 13], 20.0);
  EXPECT_DOUBLE_EQ(dj[5 * 30 + 13], 20.0);
  EXPECT_DOUBLE_EQ(dj[15 * 30 + 13], 30.0);                         // Manhattan: 20 + 10
  EXPECT_NEAR(tp[15 * 30 + 13], 10 * std::hypot(2.0, 1.0), 1e-12);  // chamfer diagonal
  for (int r = 0; r < 20; ++r) dead[std::size_t(r * 30 + 10)] = 1;  // a full wall
  const auto walled = distance_dijkstra(30, 20, 2.0, 1.0, seeds, dead);
  EXPECT_TRUE(std::isinf(walled[5 * 30 + 13]));
}

TEST(MultiDir, UnreachablePocketSucceedsAndKeepsItsValues) {
  HatchingShape s = grid_shape({0, 0, 100, 100}, 50, 50, 0.5, 2.0, tensor_of({0, 1}));
  // A closed square barrier makes a pocket no guide reaches (Fig. 20).
  s.barriers = {{{60, 60}, {90, 60}, {90, 90}, {60, 90}, {60, 60}}};
  const HatchingShape before = s;
  const LaplaceResult res = apply_multi_dir(s, {{{5, 10}, {50, 10}}, {{5, 40}, {40, 50}}});
  EXPECT_GT(res.unreachable, 150u);
  const auto dead = compute_dead_cells(s);
  int pocket = 0;
  for (int r = 0; r < 50; ++r)
    for (int c = 0; c < 50; ++c) {
      const Vec2 p = s.cell_centre(c, r);
      const std::size_t i = std::size_t(r * 50 + c);
      if (p.x > 61 && p.x < 89 && p.y > 61 && p.y < 89 && !dead[i]) {
        ++pocket;
        EXPECT_EQ(s.direction.values[i], before.direction.values[i]);
      }
      if (dead[i]) {
        EXPECT_EQ(s.direction.values[i], before.direction.values[i]);
      }
      for (double v :
           {s.direction.values[i].xx, s.direction.values[i].xy, s.direction.values[i].yy})
        EXPECT_TRUE(std::isfinite(v));
    }
  EXPECT_GT(pocket, 150);
  // Outside the pocket the guides rule: near the first guide the direction is horizontal.
  EXPECT_NEAR(tensor_angle(s.direction.at(10, 5)), 0, 1e-6);
  EXPECT_NE(s.direction.at(20, 25), before.direction.at(20, 25));
}

TEST(MultiDir, BarrierSeparatesTwoGuides) {
  HatchingShape s = grid_shape({0, 0, 100, 50}, 50, 25);
  s.barriers = {{{50.5, -1}, {50.5, 51}}};
  apply_multi_dir(s, {{{10, 25}, {40, 25}}, {{75, 5}, {75, 45}}});
  // Each side takes its own guide's direction, unmixed (the halves are not connected).
  for (int r = 0; r < 25; ++r) {
    for (int c : {0, 12, 24}) EXPECT_NEAR(tensor_angle(s.direction.at(c, r)), 0, 1e-9);
    for (int c : {26, 40, 49})
      EXPECT_NEAR(tensor_angle(s.direction.at(c, r)), std::numbers::pi / 2, 1e-9);
  }
}

}  // namespace
}  // namespace burin
