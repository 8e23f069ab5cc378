// Scene JSON version 1: what loads, with which defaults and resampling (docs/scene-format.md).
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

TEST(SceneJson, LoadsUniformShapeWithPaperDefaultResolution) {
  const Scene s = parse_scene_json(simple_shape(), "scene.json");
  ASSERT_EQ(s.shapes.size(), 1u);
  const HatchingShape& h = s.shapes[0];
  EXPECT_EQ(h.name, "sq");
  EXPECT_EQ(h.pen, 1);
  EXPECT_DOUBLE_EQ(s.canvas_width, 200);
  // Default bbox is the mask's; cell = max(200, 200) / 50 = 4 mm, so 100 mm -> 25 cells.
  EXPECT_DOUBLE_EQ(h.bbox.x0, 0);
  EXPECT_DOUBLE_EQ(h.bbox.x1, 100);
  EXPECT_EQ(h.cols, 25);
  EXPECT_EQ(h.rows, 25);
  EXPECT_EQ(h.width.size(), 625u);
  EXPECT_DOUBLE_EQ(h.spacing.values[17], 2);
  EXPECT_DOUBLE_EQ(h.step, 0);  // 0 = the engine's default (smallest spacing)
}

TEST(SceneJson, FullCanvasSquareShapeGetsFiftyByFifty) {
  const Scene s = parse_scene_json(one_shape(R"("width": 0.5, "spacing": 2, "direction": 0)",
                                             "[[[0,0],[200,0],[200,200],[0,200]]]"),
                                   "scene.json");
  EXPECT_EQ(s.shapes[0].cols, 50);
  EXPECT_EQ(s.shapes[0].rows, 50);
}

TEST(SceneJson, ExplicitKeysAreKept) {
  const Scene s = parse_scene_json(
      simple_shape(R"(, "pen": 3, "bbox": [-10, -5, 110, 120], "resolution": [12, 7], "step": 0.25,
                     "barriers": [[[10, 10], [50, 60], [70, 60]]])"),
      "scene.json");
  const HatchingShape& h = s.shapes[0];
  EXPECT_EQ(h.pen, 3);
  EXPECT_DOUBLE_EQ(h.bbox.y1, 120);
  EXPECT_EQ(h.cols, 12);
  EXPECT_EQ(h.rows, 7);
  EXPECT_EQ(h.spacing.size(), 84u);
  EXPECT_DOUBLE_EQ(h.step, 0.25);
  ASSERT_EQ(h.barriers.size(), 1u);
  EXPECT_EQ(h.barriers[0][1], (Vec2{50, 60}));
}

TEST(SceneJson, AngleIsCounterClockwiseOnThePageWithYDown) {
  const Scene s =
      parse_scene_json(one_shape(R"("width": 0.5, "spacing": 2, "direction": 30)"), "s");
  // 30 degrees CCW on a y-down page is the vector (cos 30, -sin 30).
  const double c = std::cos(std::numbers::pi / 6), sn = -std::sin(std::numbers::pi / 6);
  const Tensor t = s.shapes[0].direction.values[0];
  EXPECT_NEAR(t.xx, c * c, 1e-12);
  EXPECT_NEAR(t.xy, c * sn, 1e-12);
  EXPECT_NEAR(t.yy, sn * sn, 1e-12);
  EXPECT_LT(t.xy, 0);  // up-right on the page
}

TEST(SceneJson, DirectionVectorIsNormalised) {
  const Scene s =
      parse_scene_json(one_shape(R"("width": 0.5, "spacing": 2, "direction": [3, 4])"), "s");
  const Tensor t = s.shapes[0].direction.values[0];
  EXPECT_NEAR(t.xx, 0.36, 1e-12);
  EXPECT_NEAR(t.xy, 0.48, 1e-12);
  EXPECT_NEAR(t.yy, 0.64, 1e-12);
}

TEST(SceneJson, ScalarGridIsResampledBilinearlyAtCellCentres) {
  // 2 x 1 grid [1, 3] resampled to 4 x 1: source centres at x = 0.25, 0.75 of the box; target
  // centres at 0.125 .. 0.875 -> clamped 1, then 1.5, 2.5, clamped 3.
  const Scene s = parse_scene_json(
      one_shape(R"("resolution": [4, 1], "width": {"cols": 2, "rows": 1, "values": [1, 3]},
                   "spacing": 2, "direction": 0)"),
      "s");
  const auto& w = s.shapes[0].width.values;
  ASSERT_EQ(w.size(), 4u);
  EXPECT_DOUBLE_EQ(w[0], 1);
  EXPECT_DOUBLE_EQ(w[1], 1.5);
  EXPECT_DOUBLE_EQ(w[2], 2.5);
  EXPECT_DOUBLE_EQ(w[3], 3);
}

TEST(SceneJson, SameSizeGridIsTakenAsIsRowMajorFromTop) {
  const Scene s = parse_scene_json(one_shape(R"("resolution": [2, 2], "width": 1, "direction": 0,
                   "spacing": {"cols": 2, "rows": 2, "values": [1, 2, 3, 4]})"),
                                   "s");
  EXPECT_DOUBLE_EQ(s.shapes[0].spacing.at(1, 0), 2);
  EXPECT_DOUBLE_EQ(s.shapes[0].spacing.at(0, 1), 3);
}

TEST(SceneJson, TensorGridIsResampledComponentWise) {
  const Scene s = parse_scene_json(one_shape(R"("resolution": [3, 1], "width": 1, "spacing": 2,
                   "direction": {"cols": 1, "rows": 2, "tensors": [[1, 0, 0], [0, 0, 1]]})"),
                                   "s");
  // One target row at the box's middle: halfway between the two source rows.
  const Tensor t = s.shapes[0].direction.values[1];
  EXPECT_DOUBLE_EQ(t.xx, 0.5);
  EXPECT_DOUBLE_EQ(t.xy, 0);
  EXPECT_DOUBLE_EQ(t.yy, 0.5);
}

TEST(SceneJson, NestedMaskCurvesAreAccepted) {
  const Scene s = parse_scene_json(
      one_shape(R"("width": 1, "spacing": 2, "direction": 0)",
                "[[[0,0],[100,0],[100,100],[0,100],[0,0]], [[20,20],[80,20],[80,80],[20,80]],"
                " [[40,40],[60,40],[60,60]]]"),
      "s");
  ASSERT_EQ(s.shapes[0].mask.size(), 3u);
  EXPECT_EQ(s.shapes[0].mask[0].size(), 4u);  // the explicit closing point is dropped
}

TEST(SceneJson, MultipleShapesKeepOrder) {
  const std::string text = R"({"burin": 1, "canvas": {"width": 100, "height": 50}, "shapes": [
    {"name": "a", "mask": [[[0,0],[10,0],[10,10]]], "width": 1, "spacing": 1, "direction": 0},
    {"name": "b", "mask": [[[0,0],[10,0],[10,10]]], "width": 1, "spacing": 1, "direction": 90}]})";
  const Scene s = parse_scene_json(text, "s");
  ASSERT_EQ(s.shapes.size(), 2u);
  EXPECT_EQ(s.shapes[1].name, "b");
  EXPECT_NEAR(s.shapes[1].direction.values[0].yy, 1, 1e-12);
}

TEST(SceneJson, OpsAreReplayedAndCreateOpsNeedNoMask) {
  const std::string text = R"({"burin": 1, "canvas": {"width": 100, "height": 100}, "shapes": [
    {"name": "c", "spacing": 3, "width": 0.4,
     "ops": [{"op": "create_from_curve", "curve": [[10,10],[60,10],[60,40],[10,40]]}]}]})";
  const Scene s = parse_scene_json(text, "s");
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_DOUBLE_EQ(s.shapes[0].bbox.x1, 60);
  EXPECT_GT(s.shapes[0].cols, 0);
  EXPECT_DOUBLE_EQ(s.shapes[0].spacing.values.front(), 3);
}

TEST(SceneJson, LoadSceneReadsFilesAndNamesMissingOnes) {
  const Scene s = load_scene(BURIN_SOURCE_DIR "/tests/data/scenes/square.json");
  EXPECT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.source, BURIN_SOURCE_DIR "/tests/data/scenes/square.json");
  try {
    load_scene("/nonexistent/scene.json");
    FAIL() << "loaded a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/scene.json");
  }
}

}  // namespace
}  // namespace burin
