// Inkscape drawings and paint order (docs/inkscape.md): shapes follow the document's z-order,
// folder layers' sub-layers included; the document attribute and the layer words switch it.
#include <gtest/gtest.h>

#include <string>

#include "burin/core/hatch.hpp"
#include "burin/core/mask_boolean.hpp"
#include "burin/core/svg_import.hpp"
#include "occlusion_support.hpp"
#include "test_svg_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

std::string document(const std::string& body, const std::string& root_attrs = "") {
  return R"(<?xml version="1.0"?><svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="200mm" height="200mm" viewBox="0 0 200 200" )" +
         root_attrs + ">" + body + "</svg>";
}

std::string layer(const std::string& label, const std::string& inside) {
  return R"(<g inkscape:groupmode="layer" inkscape:label=")" + label + R"(">)" + inside + "</g>";
}

const std::string kSquare = R"(<rect id="mask-square" x="20" y="20" width="160" height="160"/>)";
const std::string kDisc = R"(<circle id="mask-disc" cx="100" cy="100" r="40"/>)";
const std::string kBar = R"(<rect id="mask-bar" x="90" y="10" width="20" height="180"/>)";

double area(const Scene& scene, std::size_t i) {
  return mask_area(scene.shapes.at(i).mask);
}

const double kSquareArea = 160.0 * 160;

TEST(SvgOcclusion, LaterLayersCoverEarlierOnes) {
  const Scene scene =
      parse_svg_scene(document(layer("back", kSquare) + layer("front", kDisc)), "d.svg");
  ASSERT_EQ(scene.shapes.size(), 2u);
  const double disc = area(scene, 1);
  EXPECT_NEAR(disc, 3.1416 * 1600, 0.01 * 1600 * 3.1416);  // the flattened circle
  EXPECT_NEAR(area(scene, 0), kSquareArea - disc, 1e-6);
  const std::vector<Mark> marks = hatch_scene(scene, {});
  EXPECT_LT(worst_intrusion(marks, 0, scene.shapes[1].mask, 0), 1e-6);
}

TEST(SvgOcclusion, SubLayersTakeTheirFoldersPlaceInTheZOrder) {
  // Document order: back, then the folder "middle" with sub-layers disc and bar, then top.
  const std::string svg =
      document(layer("back", kSquare) + layer("middle", layer("disc", kDisc) + layer("bar", kBar)) +
               layer("top", R"(<rect id="mask-top" x="150" y="150" width="40" height="40"/>)"));
  const Scene scene = parse_svg_scene(svg, "d.svg");
  ASSERT_EQ(scene.shapes.size(), 4u);
  EXPECT_EQ(scene.shapes[1].name, "disc");
  EXPECT_EQ(scene.shapes[2].name, "bar");
  // bar cuts the disc (it is later), the top square cuts nothing of the bar, all cut "back".
  const std::vector<Polyline> bar{rectangle(90, 10, 110, 190)};
  const std::vector<Polyline> disc{circle({100, 100}, 40, 360)};
  EXPECT_NEAR(area(scene, 2), 20.0 * 180, 1e-6);
  EXPECT_LT(area(scene, 1), mask_area(disc) - 20 * 75);
  const std::vector<Mark> marks = hatch_scene(scene, {});
  EXPECT_LT(worst_intrusion(marks, 1, bar, 0), 1e-6);
  EXPECT_LT(worst_intrusion(marks, 0, bar, 0), 1e-6);
  EXPECT_GT(marks_of(marks, 1), 3u);
}

TEST(SvgOcclusion, DocumentAttributeTurnsItOff) {
  const Scene scene = parse_svg_scene(
      document(layer("back", kSquare) + layer("front", kDisc), R"(data-burin-occlusion="none")"),
      "d.svg");
  EXPECT_NEAR(area(scene, 0), kSquareArea, 1e-6);
  const nlohmann::json json = svg_to_scene_json(
      document(layer("back", kSquare), R"(data-burin-occlusion="none" data-burin-halo="1.5mm")"),
      "d.svg");
  EXPECT_EQ(json["occlusion"], "none");
  EXPECT_EQ(json["halo"], 1.5);
}

TEST(SvgOcclusion, LayerWordsSetOccludesAndHalo) {
  const Scene veil =
      parse_svg_scene(document(layer("back", kSquare) + layer("veil occludes=no", kDisc)), "d.svg");
  EXPECT_NEAR(area(veil, 0), kSquareArea, 1e-6);
  const Scene halo =
      parse_svg_scene(document(layer("back", kSquare) + layer("front halo=2", kDisc)), "d.svg");
  const double ring = 3.14159 * (42 * 42 - 40 * 40);
  EXPECT_NEAR(area(veil, 0) - area(halo, 0) - area(halo, 1), ring, 0.02 * ring);
}

TEST(SvgOcclusion, MistakesAreNamed) {
  EXPECT_EQ(import_error(document(layer("back", kSquare) +
                                  R"(<g id="folder" inkscape:groupmode="layer">)" + kBar +
                                  layer("disc", kDisc) + "</g>")),
            "drawing.svg: element \"mask-bar\": is beside sub-layers; move it into the sub-layer "
            "of its hatching shape");
  EXPECT_EQ(import_error(document(R"(<g id="folder" inkscape:groupmode="layer" )"
                                  R"(inkscape:label="f spacing=2">)" +
                                  layer("disc", kDisc) + "</g>")),
            "drawing.svg: element \"folder\": holds sub-layers, so it is no hatching shape: set "
            "shape parameters on its sub-layers");
  EXPECT_EQ(import_error(document(layer("back occludes=maybe", kSquare))),
            "drawing.svg: element /svg[1]/g[1]: occludes: expected yes or no, got \"maybe\"");
  EXPECT_NE(import_error(document(layer("back", kSquare), R"(data-burin-occlusion="off")"))
                .find("data-burin-occlusion: expected \"paint-order\" or \"none\""),
            std::string::npos);
}

}  // namespace
}  // namespace burin::test
