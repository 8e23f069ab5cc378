// Choppiness and soft masks (paper 8.3) through every way in: scene JSON keys (and their
// refusals), the recipe's fill and feather ops, Inkscape layer words, and the job format.
#include <gtest/gtest.h>

#include <string>

#include "aligned_job.hpp"
#include "burin/base/error.hpp"
#include "burin/core/job.hpp"
#include "burin/core/job_writer.hpp"
#include "burin/core/scene_io.hpp"
#include "test_scene_support.hpp"
#include "test_svg_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

std::string scene_with(const std::string& keys, const std::string& ops = "[]") {
  return R"({"burin": 1, "canvas": {"width": 100, "height": 100}, "shapes": [{"name": "s",
    "mask": [[[0, 0], [100, 0], [100, 100], [0, 100]]], "resolution": [50, 50], "width": 0.5,
    "spacing": 2, "direction": 0)" +
         keys + R"(, "ops": )" + ops + "}]}";
}

std::string load_error(const std::string& text) {
  return test::load_error(text, "s.json");
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(MessyIo, SceneKeysGiveGridsOnTheShapesGrid) {
  const Scene plain = parse_scene_json(scene_with(""), "s.json");
  EXPECT_TRUE(plain.shapes[0].choppiness.values.empty());
  EXPECT_TRUE(plain.shapes[0].opacity.values.empty());
  const Scene s = parse_scene_json(
      scene_with(R"(, "choppiness": 0.4, "opacity": {"cols": 2, "rows": 1, "values": [0, 1]})"),
      "s.json");
  const HatchingShape& h = s.shapes[0];
  ASSERT_EQ(h.choppiness.size(), 2500u);
  EXPECT_EQ(h.choppiness.at(7, 9), 0.4);
  ASSERT_EQ(h.opacity.size(), 2500u);
  EXPECT_LT(h.opacity.at(0, 0), h.opacity.at(49, 0));
}

TEST(MessyIo, BadValuesAreRefusedNamingThePlace) {
  EXPECT_TRUE(has(load_error(scene_with(R"(, "choppiness": 0.95)")), "/shapes/0/choppiness"));
  EXPECT_TRUE(has(load_error(scene_with(R"(, "opacity": 1.5)")), "/shapes/0/opacity"));
  EXPECT_TRUE(has(load_error(scene_with(R"(, "opacity": -0.1)")), "/shapes/0/opacity"));
  EXPECT_TRUE(has(load_error(scene_with(R"(, "feather": 0)")), "/shapes/0/feather"));
  EXPECT_TRUE(
      has(load_error(scene_with(
              "", R"([{"op": "fill", "field": "choppiness", "kind": "simple", "value": 1}])")),
          "/shapes/0/ops/0/value"));
  EXPECT_TRUE(
      has(load_error(scene_with("", R"([{"op": "feather", "width": -2}])")), "/shapes/0/ops/0"));
}

TEST(MessyIo, FillAndFeatherOpsSetTheFields) {
  const Scene s =
      parse_scene_json(scene_with("", R"([{"op": "fill", "field": "choppiness", "kind": "linear",
        "values": [0, 0.8], "start": [0, 0], "end": [100, 0]}, {"op": "feather", "width": 10}])"),
                       "s.json");
  const HatchingShape& h = s.shapes[0];
  ASSERT_EQ(h.choppiness.size(), 2500u);
  EXPECT_NEAR(h.choppiness.at(49, 0), 0.8 * 99.0 / 100, 1e-9);  // cell centre x = 99
  ASSERT_EQ(h.opacity.size(), 2500u);
  // Cell centres 1 mm and 5 mm inside the edge, and the middle.
  EXPECT_NEAR(h.opacity.at(0, 25), 0.1, 1e-9);
  EXPECT_NEAR(h.opacity.at(2, 25), 0.5, 1e-9);
  EXPECT_EQ(h.opacity.at(25, 25), 1.0);
  // The scene key does the same as the op.
  const Scene k = parse_scene_json(scene_with(R"(, "feather": 10)"), "s.json");
  EXPECT_EQ(k.shapes[0].opacity.values, h.opacity.values);
}

// A 2 x 1 greyscale PNG, black | white, stretched over the bbox: no tone on the left half,
// the full tone on the right.
TEST(MessyIo, AnOpacityImageMasksWhereItIsBlack) {
  const std::string png =
      "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAAAAADRSSBWAAAAC0lEQVR4nGNg+"
      "A8AAQIBAEK+vGgAAAAASUVORK5CYII=";
  const Scene s = parse_scene_json(
      scene_with("", R"([{"op": "opacity_image", "image": ")" + png + R"("}])"), "s.json");
  const ScalarGrid& o = s.shapes[0].opacity;
  ASSERT_EQ(o.size(), 2500u);
  EXPECT_NEAR(o.at(10, 20), 0.0, 1e-9);
  EXPECT_NEAR(o.at(40, 20), 1.0, 1e-9);
  EXPECT_TRUE(has(load_error(scene_with("", R"([{"op": "opacity_image", "image": "nope.png"}])")),
                  "/shapes/0/ops/0/image"));
}

TEST(MessyIo, InkscapeLayerWordsGiveTheKeys) {
  const std::string svg =
      R"(<?xml version="1.0"?><svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="100mm" height="100mm" viewBox="0 0 100 100"><g inkscape:groupmode="layer" id="layer1" inkscape:label="fur choppiness=0.5 feather=8"><rect id="mask-r" x="10" y="10" width="80" height="80"/></g></svg>)";
  const Scene s = parse_svg_scene(svg, "t.svg");
  ASSERT_EQ(s.shapes.size(), 1u);
  ASSERT_FALSE(s.shapes[0].choppiness.values.empty());
  EXPECT_EQ(s.shapes[0].choppiness.values.front(), 0.5);
  ASSERT_FALSE(s.shapes[0].opacity.values.empty());
  // The corner cell's centre lies 1 mm inside (2 mm cells over the rectangle): 1 / 8.
  EXPECT_NEAR(s.shapes[0].opacity.values.front(), 0.125, 1e-9);
}

TEST(MessyIo, JobsCarryTheGridsOnlyWhenAShapeHasThem) {
  // What the first shape's view holds, read while its job buffer is alive (the view points
  // into it).
  struct Seen {
    unsigned grids = 0;
    double choppiness_123 = -1;
    std::size_t opacity_cells = 0;
  };
  auto grids_of = [](const std::string& text) {
    Aligned job(pack_job(parse_scene_json(text, "s.json"), {}));
    JobHeader h;
    EXPECT_EQ(check_job(job.data(), job.size, h), JobStatus::ok);
    ShapeView v;
    JobShapes shapes(job.data(), h);
    EXPECT_TRUE(shapes.next(v));
    Seen seen;
    seen.grids = h.grids;
    if (v.choppiness.size() > 123) seen.choppiness_123 = v.choppiness[123];
    seen.opacity_cells = v.opacity.size();
    return seen;
  };
  EXPECT_EQ(grids_of(scene_with("")).grids, 0u);
  const Seen s1 = grids_of(scene_with(R"(, "choppiness": 0.3)"));
  EXPECT_EQ(s1.grids, unsigned(kJobGridChoppiness));
  EXPECT_EQ(s1.choppiness_123, 0.3);
  EXPECT_EQ(s1.opacity_cells, 0u);
  const Seen s2 = grids_of(scene_with(R"(, "feather": 5)"));
  EXPECT_EQ(s2.grids, unsigned(kJobGridOpacity));
  EXPECT_EQ(s2.opacity_cells, 2500u);
  // An unknown bit of byte 22 is a later version's.
  std::vector<std::uint8_t> b = pack_job(parse_scene_json(scene_with(""), "s.json"), {});
  b[22] = 4;
  Aligned damaged(b);
  JobHeader h;
  EXPECT_EQ(check_job(damaged.data(), damaged.size, h), JobStatus::bad_version);
}

}  // namespace
}  // namespace burin
