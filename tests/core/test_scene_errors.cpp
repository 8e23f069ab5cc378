// Every bad scene gets one message naming the file, the JSON pointer and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_scene_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using test::load_error;
using test::one_shape;
using test::simple_shape;

// The message starts with "scene.json: <pointer>: " and mentions `expected`.
void expect_error_at(const std::string& text, const std::string& pointer,
                     const std::string& expected) {
  const std::string msg = load_error(text);
  EXPECT_EQ(msg.rfind("scene.json: " + pointer + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find(expected), std::string::npos) << msg;
}

TEST(SceneErrors, UnknownKeyNamesItsPathAndTheKnownKeys) {
  const std::string msg = load_error(one_shape(R"("width": 1, "spacng": 2, "direction": 0)"));
  EXPECT_EQ(
      msg.rfind("scene.json: /shapes/0/spacng: unknown key (expected one of: name, pen, mask,", 0),
      0u)
      << msg;
  expect_error_at(R"({"burin": 1, "canvas": {"width": 1, "height": 1, "depth": 1}, "shapes": []})",
                  "/canvas/depth", "unknown key");
  expect_error_at(R"({"burin": 1, "canvas": {"width": 1, "height": 1}, "shapes": [], "x": 0})",
                  "/x", "unknown key (expected one of: burin, canvas, occlusion, halo, shapes)");
}

TEST(SceneErrors, WrongTypesAndMissingKeys) {
  expect_error_at(simple_shape(R"(, "step": "fast")"), "/shapes/0/step",
                  "expected a number, got a string");
  expect_error_at(one_shape(R"("width": 1, "direction": 0)"), "/shapes/0",
                  "missing required key \"spacing\"");
  expect_error_at(one_shape(R"("width": 1, "spacing": true, "direction": 0)"), "/shapes/0/spacing",
                  "expected a number (mm) or a grid");
  EXPECT_EQ(load_error(simple_shape()), "");
  expect_error_at(R"({"burin": 2, "canvas": {"width": 1, "height": 1}, "shapes": []})", "/burin",
                  "expected the format version 1");
  expect_error_at(R"([1, 2])", "/", "expected an object, got an array");
  expect_error_at(simple_shape(R"(, "pen": 0)"), "/shapes/0/pen",
                  "expected an integer in [1, 1000]");
  expect_error_at(simple_shape(R"(, "pen": 1.5)"), "/shapes/0/pen", "integer");
  expect_error_at(simple_shape(R"(, "bbox": [0, 0, -1, 5])"), "/shapes/0/bbox", "x0 < x1");
  expect_error_at(one_shape(R"("width": 1, "spacing": 2, "direction": 0)", "[[[0,0],[1,0],[1]]]"),
                  "/shapes/0/mask/0/2", "expected a point [x, y]");
}

TEST(SceneErrors, OverflowingNumbersAreNotFinite) {
  expect_error_at(one_shape(R"("width": 1e999, "spacing": 2, "direction": 0)"), "/shapes/0/width",
                  "finite");
  expect_error_at(
      one_shape(R"("width": 1, "spacing": 2, "direction": 0)", "[[[0,0],[-1e400,0],[1,1]]]"),
      "/shapes/0/mask/0/1/0", "finite");
}

TEST(SceneErrors, SpacingAndWidthRanges) {
  expect_error_at(one_shape(R"("width": 1, "spacing": 0, "direction": 0)"), "/shapes/0/spacing",
                  "expected a value >= 0.05 mm, got 0");
  expect_error_at(one_shape(R"("width": 1, "spacing": 0.01, "direction": 0)"), "/shapes/0/spacing",
                  ">= 0.05");
  expect_error_at(one_shape(R"("width": -0.1, "spacing": 2, "direction": 0)"), "/shapes/0/width",
                  ">= 0 mm");
  expect_error_at(
      one_shape(R"("resolution": [2, 1], "width": {"cols": 2, "rows": 1, "values": [1, -1]},
                               "spacing": 2, "direction": 0)"),
      "/shapes/0/width/values/1", ">= 0 mm");
  expect_error_at(simple_shape(R"(, "step": 0.001)"), "/shapes/0/step", ">= 0.01 mm");
}

TEST(SceneErrors, ScenesTooLargeForTheMemoryBudgetNameTheLimit) {
  // 1000 x 1000 mm at 0.1 mm spacing: 1e8 mark points > 5e7.
  expect_error_at(one_shape(R"("width": 1, "spacing": 0.1, "direction": 0)",
                            "[[[0,0],[1000,0],[1000,1000],[0,1000]]]"),
                  "/shapes/0/spacing", "above the limit of 5e+07");
  // The same bbox at 0.2 mm fits (2.5e7).
  EXPECT_EQ(load_error(one_shape(R"("width": 1, "spacing": 0.2, "direction": 0)",
                                 "[[[0,0],[1000,0],[1000,1000],[0,1000]]]")),
            "");
  expect_error_at(simple_shape(R"(, "resolution": [3000, 3000])"), "/shapes/0/resolution",
                  "exceed the limit of 4000000 cells");
}

TEST(SceneErrors, GridsWithWrongCounts) {
  expect_error_at(
      one_shape(
          R"("width": {"cols": 2, "rows": 2, "values": [1, 2, 3]}, "spacing": 2, "direction": 0)"),
      "/shapes/0/width/values", "expected cols x rows = 4 entries, got 3");
  expect_error_at(
      one_shape(
          R"("width": 1, "spacing": 2, "direction": {"cols": 1, "rows": 1, "tensors": [[1, 0]]})"),
      "/shapes/0/direction/tensors/0", "[xx, xy, yy]");
  expect_error_at(
      one_shape(R"("width": 1, "spacing": 2, "direction": {"cols": 1, "rows": 1, "values": [0]})"),
      "/shapes/0/direction/values", "unknown key");
  expect_error_at(one_shape(R"("width": 1, "spacing": 2, "direction": [0, 0])"),
                  "/shapes/0/direction", "non-zero direction vector");
}

TEST(SceneErrors, DegenerateMaskCurves) {
  const std::string keys = R"("width": 1, "spacing": 2, "direction": 0)";
  expect_error_at(one_shape(keys, "[[[0,0],[10,0],[10,0],[0,0]]]"), "/shapes/0/mask/0",
                  "at least 3 distinct points, got 2");
  expect_error_at(one_shape(keys, "[[[0,0],[5,5],[10,10]]]"), "/shapes/0/mask/0",
                  "zero area: its points lie on one line");
  // A far point is a unit mix-up, not a flat curve.
  expect_error_at(one_shape(keys, "[[[0,0],[1e12,0],[0,10]]]"), "/shapes/0/mask/0",
                  "point 1 of the mask curve lies at (1e+12, 0), beyond 10 km");
  expect_error_at(one_shape(keys, "[]"), "/shapes/0/mask", "at least one closed curve");
}

TEST(SceneErrors, SelfAndMutuallyIntersectingMasks) {
  const std::string keys = R"("width": 1, "spacing": 2, "direction": 0)";
  // Bow tie.
  expect_error_at(one_shape(keys, "[[[0,0],[10,10],[10,0],[0,20]]]"), "/shapes/0/mask/0",
                  "crosses itself at (6.66667, 6.66667)");
  // An exact bow tie: zero signed area, yet no line holds its points.
  expect_error_at(one_shape(keys, "[[[0,0],[10,10],[10,0],[0,10]]]"), "/shapes/0/mask/0",
                  "crosses itself at (5, 5)");
  // A spike that folds back along its own edge.
  expect_error_at(one_shape(keys, "[[[0,0],[10,0],[10,10],[10,5],[0,10]]]"), "/shapes/0/mask/0",
                  "crosses itself at (10, ");
  // Two overlapping squares.
  expect_error_at(one_shape(keys, "[[[0,0],[10,0],[10,10],[0,10]], [[5,5],[15,5],[15,15],[5,15]]]"),
                  "/shapes/0/mask/1", "crosses or touches mask curve 0 at (10, 5)");
  // Touching at a vertex counts: even-odd clipping would be ambiguous there.
  expect_error_at(one_shape(keys, "[[[0,0],[10,0],[10,10],[0,10]], [[10,10],[20,10],[20,20]]]"),
                  "/shapes/0/mask/1", "crosses or touches mask curve 0 at (10, 10)");
}

TEST(SceneErrors, LargeSimpleMaskValidatesAndLargeCrossingMaskFails) {
  // A 200 000-point circle: the bucketed check must handle it (a quadratic one would take
  // minutes); then the same circle with one point pulled across the opposite side.
  std::string circle = "[[";
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    circle += (i ? ",[" : "[") + std::to_string(100 + 90 * std::cos(a)) + "," +
              std::to_string(100 + 90 * std::sin(a)) + "]";
  }
  circle += "]]";
  EXPECT_EQ(load_error(one_shape(R"("width": 1, "spacing": 2, "direction": 0)", circle)), "");
  const std::size_t first = circle.find("],[");  // replace point 1 with a far point
  const std::size_t second = circle.find("],[", first + 1);
  std::string crossing = circle.substr(0, first + 3) + "5,100" + circle.substr(second);
  expect_error_at(one_shape(R"("width": 1, "spacing": 2, "direction": 0)", crossing),
                  "/shapes/0/mask/0", "crosses itself");
}

TEST(SceneErrors, DenseDetailInsideALargeMaskValidates) {
  // A 1000 mm square with a 1 mm comb of 10 000 teeth (40 000 points) inside: a uniform grid
  // would put the whole comb into one cell and exceed the pair-test budget.
  std::string comb = "[[0,0],[1000,0],[1000,1000],[0,1000]], [";
  const int n = 10000;
  const double d = 1.0 / (2 * n);
  for (int i = 0; i < n; ++i) {
    const double x0 = 500 + 2 * i * d, x1 = x0 + d;
    for (const auto& [x, y] : {std::pair{x0, 500.5}, {x0, 501.0}, {x1, 501.0}, {x1, 500.5}})
      comb += "[" + std::to_string(x) + "," + std::to_string(y) + "],";
  }
  comb += "[501,500],[500,500]]";
  EXPECT_EQ(load_error(one_shape(R"("width": 1, "spacing": 2, "direction": 0)", "[" + comb + "]")),
            "");
}

TEST(SceneErrors, JsonSyntaxErrorsGiveLineAndColumn) {
  const std::string msg = load_error("{\"burin\": 1,\n  \"canvas\": {\"width\": 1,,\n}");
  EXPECT_EQ(msg.rfind("scene.json: line 2, column 25: invalid JSON: syntax error", 0), 0u) << msg;
  EXPECT_NE(load_error("").find("line 1, column 1"), std::string::npos);
}

TEST(SceneErrors, DuplicateKeysAreNamed) {
  expect_error_at(simple_shape(R"(, "spacing": 3)"), "/shapes/0/spacing", "duplicate key");
}

TEST(SceneErrors, DeepNestingIsRefused) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_NE(load_error(deep).find("nesting deeper than 64"), std::string::npos);
}

TEST(SceneErrors, OpsErrorsAndCreateConflicts) {
  expect_error_at(simple_shape(R"(, "ops": [{"op": "frobnicate"}])"), "/shapes/0/ops/0/op",
                  "unknown operation");
  expect_error_at(simple_shape(R"(, "ops": {"op": "density"})"), "/shapes/0/ops",
                  "expected an array");
  expect_error_at(
      simple_shape(R"(, "ops": [{"op": "create_from_curve", "curve": [[0,0],[5,0],[5,5]]}])"),
      "/shapes/0/mask", "first op creates");
}

}  // namespace
}  // namespace burin
