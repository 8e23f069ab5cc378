// A drawing written by Inkscape 1.2.2 (tests/data/inkscape/torso.svg, made by regenerate.sh
// there: mm document, layers with transforms, relative arcs, a matrix group, a rect and an
// ellipse as Inkscape's Object to Path writes them, a hidden layer) imports to the expected
// curves; a px document scales by 25.4/96.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "burin/core/scene_io.hpp"
#include "test_svg_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

const std::string kTorso = BURIN_SOURCE_DIR "/tests/data/inkscape/torso.svg";

Vec2 rotate_about(Vec2 p, Vec2 c, double degrees) {
  const double a = degrees * std::numbers::pi / 180, cs = std::cos(a), sn = std::sin(a);
  const Vec2 d = p - c;
  return {c.x + cs * d.x - sn * d.y, c.y + sn * d.x + cs * d.y};
}

class InkscapeTorso : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { json_ = new nlohmann::json(import_svg_json(kTorso)); }
  static void TearDownTestSuite() { delete json_; }
  static const nlohmann::json& shape(int i) { return (*json_)["shapes"][std::size_t(i)]; }
  static nlohmann::json* json_;
};
nlohmann::json* InkscapeTorso::json_ = nullptr;

TEST_F(InkscapeTorso, CanvasIsTheDocumentSizeAndHiddenLayersAreSkipped) {
  EXPECT_DOUBLE_EQ((*json_)["canvas"]["width"].get<double>(), 210);
  EXPECT_DOUBLE_EQ((*json_)["canvas"]["height"].get<double>(), 297);
  ASSERT_EQ((*json_)["shapes"].size(), 3u);  // torso, background, cloth; the sketch is hidden
  EXPECT_EQ(shape(0)["name"], "torso");
  EXPECT_EQ(shape(1)["name"], "background");
  EXPECT_EQ(shape(2)["name"], "cloth");
}

TEST_F(InkscapeTorso, LabelParametersBecomeShapeKeys) {
  EXPECT_DOUBLE_EQ(shape(0)["spacing"].get<double>(), 2);
  EXPECT_DOUBLE_EQ(shape(0)["width"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(shape(0)["direction"].get<double>(), 45);  // the documented default
  EXPECT_FALSE(shape(0).contains("pen"));
}

TEST_F(InkscapeTorso, RelativeArcMaskInATranslatedLayerIsTheShiftedCircle) {
  // Circle of radius 30 about (60, 80) in a layer translated by (10, 20).
  const auto mask = test::curves(shape(0)["mask"]);
  ASSERT_EQ(mask.size(), 1u);
  ASSERT_GT(mask[0].size(), 40u);
  const Vec2 centre{70, 100};
  double worst_chord = 0;
  for (std::size_t i = 0; i < mask[0].size(); ++i) {
    EXPECT_NEAR(distance(mask[0][i], centre), 30, 1e-4);
    const Vec2 mid = (mask[0][i] + mask[0][(i + 1) % mask[0].size()]) * 0.5;
    worst_chord = std::max(worst_chord, 30 - distance(mid, centre));
  }
  EXPECT_LE(worst_chord, 0.05);  // the default flattening tolerance
  // The first point is where the path starts: m 90,80 shifted.
  EXPECT_NEAR(mask[0][0].x, 100, 1e-4);
  EXPECT_NEAR(mask[0][0].y, 100, 1e-4);
}

TEST_F(InkscapeTorso, RelativeBarrierCommandsAndTranslation) {
  const auto barriers = test::curves(shape(0)["barriers"]);
  ASSERT_EQ(barriers.size(), 1u);
  const Polyline& b = barriers[0];
  // m 40,60 c 5,10 15,10 20,0 l 10,5 h 5 in a layer translated by (10, 20).
  EXPECT_NEAR(b.front().x, 50, 1e-4);
  EXPECT_NEAR(b.front().y, 80, 1e-4);
  EXPECT_NEAR(b.back().x, 50 + 20 + 10 + 5, 1e-4);
  EXPECT_NEAR(b.back().y, 80 + 5, 1e-4);
  // The cubic's midpoint (t = 1/2): (40 + 10, 60 + 7.5) + (10, 20), on the polyline within 0.05.
  EXPECT_LE(test::max_deviation({{60, 87.5}}, b), 0.05);
}

TEST_F(InkscapeTorso, GuidesInAMatrixGroupBecomeAMultiDirOp) {
  ASSERT_TRUE(shape(0).contains("ops"));
  const auto& op = shape(0)["ops"][0];
  EXPECT_EQ(op["op"], "multi_dir");
  const auto guides = test::curves(op["guides"]);
  ASSERT_EQ(guides.size(), 2u);
  const auto map = [](Vec2 p) {  // matrix(0.8660254,0.5,-0.5,0.8660254,20,-10), then (10, 20)
    return Vec2{0.8660254 * p.x - 0.5 * p.y + 20 + 10, 0.5 * p.x + 0.8660254 * p.y - 10 + 20};
  };
  EXPECT_NEAR(guides[0].front().x, map({40, 70}).x, 1e-4);
  EXPECT_NEAR(guides[0].front().y, map({40, 70}).y, 1e-4);
  EXPECT_NEAR(guides[0].back().x, map({80, 70}).x, 1e-4);
  EXPECT_NEAR(guides[1].back().y, map({80, 90}).y, 1e-4);
  EXPECT_LE(test::max_deviation({map({60, 85})}, guides[1]), 0.05);  // the quadratic's middle
}

TEST_F(InkscapeTorso, DataAttributesRotatedRectEllipseHoleAndSkewedBarrier) {
  const auto& s = shape(1);
  EXPECT_DOUBLE_EQ(s["spacing"].get<double>(), 3);
  EXPECT_DOUBLE_EQ(s["direction"].get<double>(), -30);
  EXPECT_EQ(s["resolution"], nlohmann::json::array({30, 40}));
  EXPECT_EQ(s["pen"], 2);
  const auto mask = test::curves(s["mask"]);
  ASSERT_EQ(mask.size(), 2u);
  ASSERT_EQ(mask[0].size(), 4u);  // the rect's path "m 120,150 h 60 v 80 h -60 z": its corners
  const Vec2 corners[] = {{120, 150}, {180, 150}, {180, 230}, {120, 230}};
  for (int i = 0; i < 4; ++i) {
    const Vec2 want = rotate_about(corners[i], {150, 190}, 15);
    EXPECT_NEAR(mask[0][std::size_t(i)].x, want.x, 1e-4);
    EXPECT_NEAR(mask[0][std::size_t(i)].y, want.y, 1e-4);
  }
  for (Vec2 p : mask[1])  // the ellipse hole (four arcs), by class="mask"
    EXPECT_NEAR(std::pow((p.x - 150) / 10, 2) + std::pow((p.y - 190) / 20, 2), 1, 1e-4);
  const auto barrier = test::curves(s["barriers"])[0];
  const double k = std::tan(10 * std::numbers::pi / 180);
  EXPECT_NEAR(barrier[0].x, 130 + k * 200, 1e-4);
  EXPECT_NEAR(barrier[1].x, 130 + k * 230, 1e-4);
}

TEST_F(InkscapeTorso, SourceStrokesBecomeACreateOpWithTheirWidths) {
  const auto& s = shape(2);
  EXPECT_FALSE(s.contains("mask"));
  const auto& op = s["ops"][0];
  EXPECT_EQ(op["op"], "create_from_strokes");
  EXPECT_EQ(op["widths"], nlohmann::json::array({0.2, 0.6}));
  const auto strokes = test::curves(op["strokes"]);
  ASSERT_EQ(strokes.size(), 2u);
  EXPECT_NEAR(strokes[1].front().y, 280, 1e-4);
  EXPECT_NEAR(strokes[1].back().x, 140, 1e-4);
}

TEST_F(InkscapeTorso, LoadSceneTakesTheSvgDirectly) {
  const Scene scene = load_scene(kTorso);
  ASSERT_EQ(scene.shapes.size(), 3u);
  EXPECT_EQ(scene.shapes[1].pen, 2);
  EXPECT_EQ(scene.shapes[1].cols, 30);
  EXPECT_EQ(scene.shapes[1].rows, 40);
  // The created shape's bbox is that of both source strokes.
  EXPECT_NEAR(scene.shapes[2].bbox.x0, 20, 1e-6);
  EXPECT_NEAR(scene.shapes[2].bbox.x1, 140, 1e-6);
  // Stroke 2 (20,280) c 40,-10 80,10 120,0 dips lowest at t = (3 + sqrt 3) / 6.
  const double t = (3 + std::sqrt(3.0)) / 6, u = 1 - t;
  const double lowest = 280 + 3 * u * u * t * -10 + 3 * u * t * t * 10;
  EXPECT_NEAR(scene.shapes[2].bbox.y1, lowest, 0.05);
  // Same as parsing the imported JSON.
  const Scene via_json = parse_scene_json(import_svg_json(kTorso).dump(), "torso.json");
  EXPECT_EQ(via_json.shapes[0].mask, scene.shapes[0].mask);
}

TEST(SvgUnits, PxDocumentScalesBy25_4Over96) {
  const nlohmann::json j = import_svg_json(BURIN_SOURCE_DIR "/tests/data/inkscape/letter-px.svg");
  EXPECT_NEAR(j["canvas"]["width"].get<double>(), 210, 1e-4);
  EXPECT_NEAR(j["canvas"]["height"].get<double>(), 297, 1e-4);
  EXPECT_EQ(j["shapes"][0]["name"], "Layer 1");
  const auto mask = test::curves(j["shapes"][0]["mask"]);
  EXPECT_NEAR(mask[0][0].x, 25.4, 1e-4);  // x = 96 px
  EXPECT_NEAR(mask[0][0].y, 50.8, 1e-4);
  EXPECT_NEAR(mask[0][2].x, 76.2, 1e-4);  // x + width = 288 px
}

TEST(SvgUnits, InchCmPtAndViewBoxScaling) {
  auto first_point = [](const std::string& root) {
    const nlohmann::json j = svg_to_scene_json(test::drawing("", root), "u.svg");
    return std::pair{j["canvas"]["width"].get<double>(),
                     test::curves(j["shapes"][0]["mask"])[0][0]};
  };
  // 4 in wide, user unit = 1/100 in: the tiny mask at (1, 1) user units is at 0.254 mm.
  auto [w, p] = first_point(R"(width="4in" height="2in" viewBox="0 0 400 200")");
  EXPECT_NEAR(w, 101.6, 1e-6);
  EXPECT_NEAR(p.x, 0.254, 1e-6);
  std::tie(w, p) = first_point(R"(width="10cm" height="10cm" viewBox="-10 0 50 50")");
  EXPECT_NEAR(w, 100, 1e-6);
  EXPECT_NEAR(p.x, (1 + 10) * 2, 1e-6);                           // viewBox min-x shifts
  std::tie(w, p) = first_point(R"(width="72pt" height="72pt")");  // no viewBox: px user units
  EXPECT_NEAR(w, 25.4, 1e-6);
  EXPECT_NEAR(p.x, 25.4 / 96, 1e-5);  // coordinates are kept to 10 nm
  // Aspect ratio kept (xMidYMid meet): 200 x 100 mm page, square viewBox -> centred.
  std::tie(w, p) = first_point(R"(width="200mm" height="100mm" viewBox="0 0 10 10")");
  EXPECT_NEAR(p.x, 50 + 1 * 10, 1e-6);
  EXPECT_NEAR(p.y, 10, 1e-6);
}

}  // namespace
}  // namespace burin
