// Bad drawings: one message naming the file, the element (or line) and what is wrong.
#include <gtest/gtest.h>

#include "test_svg_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using test::drawing;
using test::import_error;

void expect_message(const std::string& svg, const std::string& start,
                    const std::string& part = "") {
  const std::string msg = import_error(svg);
  EXPECT_EQ(msg.rfind(start, 0), 0u) << msg << "\n  wanted: " << start;
  EXPECT_NE(msg.find(part), std::string::npos) << msg;
}

TEST(SvgErrors, UnmarkedGeometryNamesItsId) {
  expect_message(drawing(R"(<path id="path42" d="M 0 0 L 5 5"/>)"),
                 "drawing.svg: element \"path42\": not marked as mask");
}

TEST(SvgErrors, ALayerNameIsNeverARole) {
  const std::string svg =
      R"(<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="10mm" height="10mm" viewBox="0 0 10 10">)";
  expect_message(
      svg +
          R"(<g id="layer1" inkscape:label="masked torso"><path id="path1" d="M0 0 H 5 V 5 Z"/></g></svg>)",
      "drawing.svg: element \"path1\": not marked as mask");
  const nlohmann::json j = svg_to_scene_json(
      svg +
          R"(<g id="layer1" inkscape:label="mask study"><g inkscape:label="masks"><path d="M0 0 H 5 V 5 Z"/></g></g></svg>)",
      "d.svg");
  EXPECT_EQ(j["shapes"][0]["name"], "mask study");
  EXPECT_EQ(j["shapes"][0]["mask"].size(), 1u);  // the role came from the inner group
}

TEST(SvgErrors, ElementsWithoutIdAreNamedByPosition) {
  expect_message(drawing(R"(<path d="M 0 0 L 5 5"/>)"),
                 "drawing.svg: element /svg[1]/g[1]/path[1]: not marked");
}

TEST(SvgErrors, MaskProblemsAreMappedBackToTheElement) {
  expect_message(
      drawing(R"(<path id="mask-bow" d="M 10 10 L 20 20 L 20 10 L 10 30 Z"/>)"),
      "drawing.svg: element \"mask-bow\": mask curve crosses itself at (16.6667, 16.6667)");
  // An exact bow tie has zero signed area, but its points are not on one line: it crosses.
  expect_message(drawing(R"(<path id="mask-tie" d="M 10 10 L 20 20 L 20 10 L 10 20 Z"/>)"),
                 "drawing.svg: element \"mask-tie\": mask curve crosses itself at (15, 15)");
  // The other curve is named as the drawing names it, not by its number in the scene.
  expect_message(drawing(R"(<rect id="mask-big" x="2" y="2" width="10" height="10"/>)"),
                 "drawing.svg: element \"mask-big\": mask curve crosses or touches mask element "
                 "\"mask-tiny\" at (");
  expect_message(drawing(R"(<path id="mask-two" d="M 50 50 h 10 v 10 z M 70 70 h 10 h 10 z"/>)"),
                 "drawing.svg: element \"mask-two\", subpath 2:", "zero area");
}

TEST(SvgErrors, OpenMaskPathsAreRefusedNotClosedOrCalledCrossing) {
  // An S: closing it would cross it; a C: closing it would silently add an edge.
  expect_message(drawing(R"(<path id="mask-s" d="M 10 10 C 40 10 40 30 20 30 S 0 50 30 50"/>)"),
                 "drawing.svg: element \"mask-s\": is a mask but it is open: it ends at (30, "
                 "50) mm, not at its start (10, 10) mm; close it");
  expect_message(drawing(R"(<path id="mask-c" d="M 30 10 C 0 10 0 40 30 40"/>)"),
                 "drawing.svg: element \"mask-c\": is a mask but it is open");
  // Ending where it started is closed enough, with or without Z.
  EXPECT_EQ(
      test::import_error(drawing(R"(<path id="mask-loop" d="M 30 30 h 10 v 10 h -10 v -10"/>)")),
      "");
}

TEST(SvgErrors, ShapeParameterProblemsNameTheLayer) {
  const std::string svg =
      R"(<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="10mm" height="10mm" viewBox="0 0 10 10">)";
  expect_message(
      svg +
          R"(<g id="layer1" inkscape:label="a spacing=0.001"><rect id="mask" width="5" height="5"/></g></svg>)",
      "drawing.svg: layer \"a\" (element \"layer1\"): spacing: expected a value >= 0.05 mm");
  expect_message(
      svg +
          R"(<g id="layer1" inkscape:label="a spacnig=2"><rect id="mask" width="5" height="5"/></g></svg>)",
      "drawing.svg: element \"layer1\": unknown shape parameter \"spacnig\"");
  expect_message(
      svg +
          R"(<g id="layer1" data-burin-resolution="12"><rect id="mask" width="5" height="5"/></g></svg>)",
      "drawing.svg: element \"layer1\": resolution: expected COLSxROWS");
  expect_message(
      svg +
          R"(<g id="layer1" inkscape:label="a width=1" data-burin-width="2"><rect id="mask" width="5" height="5"/></g></svg>)",
      "drawing.svg: element \"layer1\":", "given twice");
  expect_message(svg + R"(<g id="layer1"><path id="barrier" d="M0 0 L 1 1"/></g></svg>)",
                 "drawing.svg: element \"layer1\": has no mask");
  expect_message(svg + R"(<g id="layer1"><path id="source" d="M0 0 L 1 1"/></g></svg>)",
                 "drawing.svg: element \"layer1\": needs exactly two source strokes");
  expect_message(svg + R"(<path id="mask" d="M0 0 L 1 1 L 0 1"/></svg>)",
                 "drawing.svg: element \"mask\": is outside any layer");
  expect_message(svg + "</svg>", "drawing.svg: no hatching shapes");
}

TEST(SvgErrors, DocumentProblems) {
  expect_message("<svg><g>\n<path d='M 0 0'/>\n</svgg>", "drawing.svg: line 3, column",
                 "invalid XML");
  expect_message("<html/>", "drawing.svg: not an SVG document");
  expect_message(drawing("", R"(width="100%" height="100%")"),
                 "drawing.svg: <svg>: attribute width of <svg>");
  expect_message(drawing("", R"(width="10mm" height="10mm" viewBox="0 0 0 10")"),
                 "drawing.svg: <svg>: viewBox");
  expect_message(drawing("", R"(width="10em" height="10mm")"),
                 "drawing.svg: <svg>:", "unsupported length unit \"em\"");
  expect_message(drawing(R"(<use id="clone1" href="#mask-tiny"/>)"),
                 "drawing.svg: element \"clone1\": clones");
}

TEST(SvgErrors, AbsurdInputsAreBounded) {
  std::string deep;
  for (int i = 0; i < 150; ++i) deep += "<g>";
  for (int i = 0; i < 150; ++i) deep += "</g>";
  expect_message(drawing(deep), "drawing.svg: element /svg[1]/g[1]/g[1]", "nested deeper than 100");
  // Large arcs of a 1 km circle at 0.05 mm: 10 000 points each; 201 of them exceed the cap.
  std::string d = "M 0 0";
  for (int i = 0; i < 101; ++i) d += " A 1e6 1e6 0 1 1 1 0 A 1e6 1e6 0 1 1 0 0";
  expect_message(
      drawing(R"(<path id="barrier-huge" d=")" + d + "\"/>"),
      "drawing.svg: element \"barrier-huge\": path flattens to more than 2000000 points");
}

TEST(SvgErrors, MissingFileIsNamed) {
  try {
    import_svg_json("/nonexistent/drawing.svg");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/drawing.svg");
  }
}

}  // namespace
}  // namespace burin
