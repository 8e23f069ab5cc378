// Replaying recipes from JSON: every op reachable by name, errors name the op index and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "burin/base/error.hpp"
#include "burin/core/ops.hpp"
#include "test_ops_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using nlohmann::json;

std::vector<HatchingShape> replay(const HatchingShape& base, const std::string& ops,
                                  const std::string& dir = ".") {
  Scene scene;
  scene.canvas_width = 100;
  scene.canvas_height = 50;
  return replay_ops(base, json::parse(ops), scene, "scene.json", "/shapes/0/ops", dir);
}

// The InputError's place for a recipe, or "" when it replays fine.
std::string error_place(const std::string& ops) {
  try {
    replay(test::grid_shape({0, 0, 100, 50}, 20, 10), ops);
  } catch (const InputError& e) {
    return e.place();
  }
  return "";
}

TEST(OpsReplay, ErrorsNameTheOpIndexAndField) {
  const std::string fill_ok = R"({"op": "fill", "field": "width", "kind": "simple", "value": 1})";
  EXPECT_EQ(error_place("[" + fill_ok + "]"), "");
  EXPECT_EQ(error_place("[" + fill_ok + R"(, {"op": "multiply", "field": "width", "factor": -2}])"),
            "/shapes/0/ops/1/factor");
  EXPECT_EQ(error_place(R"([{"op": "blend", "field": "width", "stroke": [[0, 0], [5, 5]],
                              "radius": "far", "width": 1}])"),
            "/shapes/0/ops/0/radius");
  EXPECT_EQ(error_place(R"([{"op": "fill", "field": "direction", "kind": "linear",
                              "stroke": [[0, 0], [1, 1], [2]]}])"),
            "/shapes/0/ops/0/stroke/2");
  EXPECT_EQ(error_place(R"([{"op": "crosshatch", "angle": 120, "layers": 2}])"),
            "/shapes/0/ops/0/angle");
  EXPECT_EQ(error_place(R"([{"op": "crosshatch", "angle": 45, "layers": 2, "colour": 1}])"),
            "/shapes/0/ops/0/colour");
  EXPECT_EQ(error_place(R"([{"op": "twirl"}])"), "/shapes/0/ops/0/op");
  EXPECT_EQ(error_place(R"([{"op": "multi_dir"}])"), "/shapes/0/ops/0");  // missing "guides"
  EXPECT_EQ(error_place(R"([{"op": "mask_add", "curve": [[0, 0], [9, 9], [9, 0], [0, 9]]}])"),
            "/shapes/0/ops/0/curve");
  EXPECT_EQ(error_place(R"([{"op": "fill", "field": "spacing", "kind": "linear",
                              "values": [1, 0.001], "start": [0, 0], "end": [1, 0]}])"),
            "/shapes/0/ops/0/values/1");
  EXPECT_EQ(error_place(R"([)" + fill_ok + R"(, {"op": "create_from_curve",
                              "curve": [[0, 0], [9, 0], [9, 9]]}])"),
            "/shapes/0/ops/1");  // create ops come first
  EXPECT_EQ(error_place(R"([{"op": "width_from_image", "image": "no-such.png", "max_width": 1}])"),
            "/shapes/0/ops/0/image");
}

TEST(OpsReplay, MessagesSayWhatWasExpected) {
  try {
    replay(test::grid_shape({0, 0, 100, 50}, 20, 10), R"([{"op": "density", "factor": "x"}])");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "scene.json: /shapes/0/ops/0/factor: density: expected a number in [1e-06, 1e+06], "
              "got the string \"x\"");
  }
}

TEST(OpsReplay, CrosshatchReturnsTheShapeAndItsCopiesAndLaterOpsApplyToAll) {
  const auto out = replay(test::grid_shape({0, 0, 100, 50}, 20, 10), R"([
      {"op": "crosshatch", "angle": 90, "layers": 2},
      {"op": "multiply", "field": "width", "factor": 3}])");
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].name, "s");
  EXPECT_EQ(out[1].name, "s#1");
  EXPECT_EQ(out[2].name, "s#2");
  for (const auto& s : out) EXPECT_NEAR(s.width.values[0], 1.5, 1e-12);
  const double a0 = tensor_angle(out[0].direction.values[7]);
  EXPECT_NEAR(test::angle_diff(tensor_angle(out[1].direction.values[7]), a0), std::numbers::pi / 4,
              1e-9);
  EXPECT_NEAR(std::fabs(test::angle_diff(tensor_angle(out[2].direction.values[7]), a0)),
              std::numbers::pi / 2, 1e-9);
}

TEST(OpsReplay, CreateOpsBuildTheShapeFromABareBase) {
  HatchingShape base;  // what the loader passes for a created shape: name and 1 x 1 defaults
  base.name = "created";
  base.width = ScalarGrid(1, 1, 0.7);
  base.spacing = ScalarGrid(1, 1, 1.25);
  base.direction = TensorGrid(1, 1, Tensor{});
  const auto out = replay(base, R"([{"op": "create_from_strokes", "cell": 5,
      "strokes": [[[10, 10], [60, 10]], [[10, 40], [60, 40]]], "widths": [0.2, 0.6]},
      {"op": "density", "factor": 0.5}])");
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].cols, 10);
  EXPECT_EQ(out[0].rows, 6);
  EXPECT_NEAR(out[0].spacing.values[0], 2.5, 1e-12);  // the base's spacing, then density 1/0.5
  EXPECT_NEAR(out[0].width.at(3, 0), 0.4, 1e-9);
  EXPECT_NEAR(out[0].width.at(3, 5), 1.2, 1e-9);
  EXPECT_TRUE(ops_create_shape(json::parse(R"([{"op": "create_from_curve"}])")));
  EXPECT_FALSE(ops_create_shape(json::parse(R"([{"op": "fill"}])")));
}

TEST(OpsReplay, WidthFromImageUsesTwoPixelCellsAndDarkMeansWide) {
  // 20 x 10 pixels on the 100 x 50 mm canvas: 5 mm pixels, so 10 mm cells.
  GreyImage img;
  img.width = 20;
  img.height = 10;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) img.darkness.push_back(x < 10 ? 1.0 : (y < 5 ? 0.0 : 0.5));
  const auto dir = std::filesystem::temp_directory_path() / "burin-test-ops-image";
  std::filesystem::create_directories(dir);
  save_grey_png((dir / "w.png").string(), img);
  const auto out =
      replay(test::grid_shape({0, 0, 100, 50}, 7, 3, 0.5, 1.5),
             R"([{"op": "width_from_image", "image": "w.png", "max_width": 2}])", dir.string());
  const HatchingShape& s = out.at(0);
  EXPECT_EQ(s.cols, 10);
  EXPECT_EQ(s.rows, 5);
  EXPECT_NEAR(s.width.at(2, 1), 2.0, 1e-12);    // black
  EXPECT_NEAR(s.width.at(7, 0), 0.0, 1e-12);    // white
  EXPECT_NEAR(s.width.at(7, 4), 1.0, 0.01);     // mid grey (8-bit)
  EXPECT_NEAR(s.spacing.at(9, 4), 1.5, 1e-12);  // resampled to the new resolution
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace burin
