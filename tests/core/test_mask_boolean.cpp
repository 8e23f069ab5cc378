// Mask editing (paper 4.2): areas of the even-odd region after CGAL Booleans, bbox growth.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "burin/core/mask_boolean.hpp"
#include "burin/core/ops.hpp"
#include "test_ops_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using test::circle;
using test::ngon_area;

// Independent of CGAL: shoelace areas signed by nesting depth (curves never cross).
bool inside(const Polyline& poly, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      in = !in;
  return in;
}
double even_odd_area(const std::vector<Polyline>& mask) {
  double total = 0;
  for (std::size_t k = 0; k < mask.size(); ++k) {
    double a = 0;
    const Polyline& p = mask[k];
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += cross(p[j], p[i]);
    // Depth from a point just inside this curve, near its first edge's midpoint.
    const Vec2 m = (p[0] + p[1]) * 0.5, e = p[1] - p[0];
    const Vec2 n = Vec2{-e.y, e.x} * (1e-6 / length(e)) * (a > 0 ? 1 : -1);
    int depth = 0;
    for (std::size_t o = 0; o < mask.size(); ++o)
      if (o != k && inside(mask[o], m + n)) ++depth;
    total += (depth % 2 ? -1 : 1) * std::fabs(a) / 2;
  }
  return total;
}

constexpr int kSides = 720;  // polygons standing in for circles
const Polyline kSquare{{0, 0}, {100, 0}, {100, 100}, {0, 100}};

TEST(MaskBoolean, RemovingADiscGivesTheExpectedArea) {
  const auto mask = mask_difference({kSquare}, circle({50, 50}, 20, kSides));
  const double expected = 10000 - ngon_area(20, kSides);
  EXPECT_NEAR(even_odd_area(mask), expected, 1e-3 * expected);
  EXPECT_NEAR(mask_area(mask), expected, 1e-3 * expected);
  EXPECT_EQ(mask.size(), 2u);  // outer square and the hole
}

TEST(MaskBoolean, AddingOverlappingAreaCountsTheOverlapOnce) {
  const auto mask = mask_union({kSquare}, circle({100, 50}, 30, kSides));  // half of it overlaps
  const double expected = 10000 + ngon_area(30, kSides) / 2;
  EXPECT_NEAR(even_odd_area(mask), expected, 1e-3 * expected);
  EXPECT_EQ(mask.size(), 1u);
}

TEST(MaskBoolean, NestedCurvesStayHolesAndIslands) {
  // Even-odd: the square with a 60 x 60 hole.
  const Polyline hole{{20, 20}, {80, 20}, {80, 80}, {20, 80}};
  const double holed = 10000 - 3600;
  EXPECT_NEAR(mask_area({kSquare, hole}), holed, 1e-9);
  // A disc inside the hole becomes an island; removing one from the solid ring makes a hole.
  const auto island = mask_union({kSquare, hole}, circle({50, 50}, 10, kSides));
  EXPECT_NEAR(even_odd_area(island), holed + ngon_area(10, kSides), 1e-3 * holed);
  const auto ring = mask_difference({kSquare, hole}, circle({10, 50}, 5, kSides));
  EXPECT_NEAR(even_odd_area(ring), holed - ngon_area(5, kSides), 1e-3 * holed);
  // Removing area that is already a hole changes nothing.
  EXPECT_NEAR(even_odd_area(mask_difference({kSquare, hole}, circle({50, 50}, 10, kSides))), holed,
              1e-6);
}

TEST(MaskBoolean, BadCurvesAreNamed) {
  EXPECT_EQ(closed_curve_problem({{0, 0}, {1, 1}}),
            "a closed curve needs at least 3 distinct points");
  EXPECT_NE(closed_curve_problem({{0, 0}, {10, 10}, {10, 0}, {0, 10}}), "");  // a bow tie
  EXPECT_NE(closed_curve_problem({{0, 0}, {5, 5}, {10, 10}}), "");            // no area
  EXPECT_EQ(closed_curve_problem({{0, 0}, {10, 0}, {10, 10}, {0, 0}}), "");   // closing point ok
}

TEST(MaskOps, AddingBeyondTheBoxGrowsTheGridAndKeepsOldValues) {
  HatchingShape s = test::grid_shape({0, 0, 100, 100}, 10, 10);
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 10; ++c) s.width.at(c, r) = 0.1 + 0.01 * c + 0.02 * r;
  s.mask = {kSquare};
  const HatchingShape before = s;
  const nlohmann::json ops = nlohmann::json::parse(R"([
    {"op": "mask_add", "curve": [[90, 40], [135, 40], [135, 60], [90, 60]]},
    {"op": "mask_remove", "curve": [[40, 40], [60, 40], [60, 60], [40, 60]]}])");
  const auto out = replay_ops(s, ops, Scene{}, "t.json", "/shapes/0/ops", ".");
  ASSERT_EQ(out.size(), 1u);
  const HatchingShape& g = out[0];
  EXPECT_EQ(g.cols, 14);  // 35 mm more at 10 mm cells, whole cells only
  EXPECT_EQ(g.rows, 10);
  EXPECT_DOUBLE_EQ(g.bbox.x1, 140);
  EXPECT_DOUBLE_EQ(g.cell_w(), 10);
  double lo = 1e9, hi = -1e9;
  for (double w : before.width.values) lo = std::min(lo, w), hi = std::max(hi, w);
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 10; ++c) EXPECT_EQ(g.width.at(c, r), before.width.at(c, r));
    for (int c = 10; c < 14; ++c) {  // Laplacian outside: bounded by the old border values
      EXPECT_GE(g.width.at(c, r), lo - 1e-12);
      EXPECT_LE(g.width.at(c, r), hi + 1e-12);
    }
  }
  for (double sp : g.spacing.values) EXPECT_NEAR(sp, 2.0, 1e-9);  // constant data stays constant
  EXPECT_NEAR(even_odd_area(g.mask), 10000 + 35 * 20 - 20 * 20, 1e-6);
}

}  // namespace
}  // namespace burin
