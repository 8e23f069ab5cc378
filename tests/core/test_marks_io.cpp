// Marks files: the exact JSON form, a lossless round trip at 0.1 µm, and SVG outlines whose
// width follows the marks (tapers visible).
#include <gtest/gtest.h>

#include <pugixml.hpp>
#include <sstream>

#include "burin/base/error.hpp"
#include "burin/core/marks_io.hpp"
#include "burin/core/svg_import.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

Mark straight_mark(double width_start, double width_end) {
  Mark m;
  m.shape = "torso";
  for (int i = 0; i <= 10; ++i)
    m.points.push_back({10.0 + i, 20.0, width_start + (width_end - width_start) * i / 10.0});
  return m;
}

TEST(MarksJson, ExactFormat) {
  Mark m;
  m.shape = "a \"b\"";
  m.points = {{1, 2, 0.5}, {3.25, -4.00004, 0}};
  std::ostringstream out;
  write_marks_json(out, {m});
  EXPECT_EQ(out.str(),
            "{\"burin\": 1, \"marks\": [\n"
            "{\"shape\": \"a \\\"b\\\"\", \"points\": [[1, 2, 0.5], [3.25, -4, 0]]}\n"
            "]}\n");
  std::ostringstream empty;
  write_marks_json(empty, {});
  EXPECT_EQ(empty.str(), "{\"burin\": 1, \"marks\": []}\n");
}

TEST(MarksJson, RoundTripKeepsShapesAndPointsToATenthOfAMicron) {
  std::vector<Mark> marks{straight_mark(0, 0.8), straight_mark(0.3, 0.3)};
  marks[1].shape = "cloth";
  marks[1].points[3].y = 20.123456789;
  std::ostringstream out;
  write_marks_json(out, marks);
  const std::vector<Mark> back = parse_marks_json(out.str(), "m.json");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].shape, "cloth");
  ASSERT_EQ(back[0].points.size(), 11u);
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t i = 0; i < 11; ++i) {
      EXPECT_NEAR(back[k].points[i].x, marks[k].points[i].x, 0.5e-4);
      EXPECT_NEAR(back[k].points[i].y, marks[k].points[i].y, 0.5e-4);
      EXPECT_NEAR(back[k].points[i].width, marks[k].points[i].width, 0.5e-4);
    }
  // Same marks, same bytes.
  std::ostringstream again;
  write_marks_json(again, marks);
  EXPECT_EQ(again.str(), out.str());
}

// The flag is written only when set (other files keep their bytes) and read back; a file
// without it reads as false.
TEST(MarksJson, PassesFollowWidthIsKeptAndOptional) {
  std::vector<Mark> marks{straight_mark(0, 0.8), straight_mark(0.3, 0.3)};
  marks[1].passes_follow_width = true;
  std::ostringstream out;
  write_marks_json(out, marks);
  EXPECT_EQ(out.str().find("passes_follow_width"), out.str().rfind("passes_follow_width"));
  const std::vector<Mark> back = parse_marks_json(out.str(), "m.json");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_FALSE(back[0].passes_follow_width);
  EXPECT_TRUE(back[1].passes_follow_width);
  EXPECT_FALSE(parse_marks_json(R"({"burin": 1, "marks": [{"shape": "a", "points": []}]})", "m")
                   .at(0)
                   .passes_follow_width);
  try {
    parse_marks_json(
        R"({"burin": 1, "marks": [{"shape": "a", "passes_follow_width": 1, "points": []}]})",
        "m.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "/marks/0/passes_follow_width");
  }
}

TEST(MarksJson, BadFilesNameThePlace) {
  try {
    parse_marks_json(R"({"burin": 1, "marks": [{"shape": "a", "points": [[1, 2]]}]})", "m.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "/marks/0/points/0");
  }
  EXPECT_THROW(parse_marks_json("{", "m.json"), InputError);
  EXPECT_THROW(parse_marks_json(R"({"burin": 2, "marks": []})", "m.json"), InputError);
}

TEST(MarksOutline, OffsetsByHalfTheWidthAndTapersToAPoint) {
  const Polyline o = mark_outline(straight_mark(0, 1.0));
  ASSERT_EQ(o.size(), 22u);               // left side forward, right side back
  EXPECT_EQ(o.front(), o.back());         // zero width at the start: the outline meets in a point
  EXPECT_NEAR(o[10].y, 20 + 0.5, 1e-12);  // end of the left side: +width/2
  EXPECT_NEAR(o[11].y, 20 - 0.5, 1e-12);  // start of the way back: -width/2
  EXPECT_NEAR(o[5].y - o[16].y, 0.5, 1e-12);  // halfway: full width 0.5
  // A bend keeps the offset perpendicular to the bisector.
  Mark bent;
  bent.points = {{0, 0, 1}, {10, 0, 1}, {10, 10, 1}};
  const Polyline b = mark_outline(bent);
  EXPECT_NEAR(distance(b[1], {10, 0}), 0.5, 1e-12);
}

TEST(MarksSvg, CanvasInMillimetresOnePathPerMarkAndOptionalMasks) {
  Scene scene;
  scene.canvas_width = 210;
  scene.canvas_height = 297;
  HatchingShape s;
  s.mask = {{{0, 0}, {50, 0}, {50, 50}}};
  s.barriers = {{{1, 1}, {2, 2}}};
  scene.shapes.push_back(s);
  std::vector<Mark> marks{straight_mark(0, 0.5), straight_mark(0.2, 0.2)};
  marks[1].pen = 2;
  for (bool show : {false, true}) {
    std::ostringstream out;
    MarksSvgOptions options;
    options.show_mask = show;
    write_marks_svg(out, marks, scene, options);
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_string(out.str().c_str())) << out.str();
    const pugi::xml_node svg = doc.child("svg");
    EXPECT_STREQ(svg.attribute("width").value(), "210mm");
    EXPECT_STREQ(svg.attribute("viewBox").value(), "0 0 210 297");
    const pugi::xml_node g = svg.find_child_by_attribute("g", "id", "marks");
    std::size_t paths = 0;
    for (pugi::xml_node p = g.child("path"); p; p = p.next_sibling("path")) ++paths;
    EXPECT_EQ(paths, 2u);
    EXPECT_STRNE(g.first_child().attribute("fill").value(),
                 g.last_child().attribute("fill").value());
    EXPECT_EQ(bool(svg.find_child_by_attribute("g", "id", "masks")), show);
    EXPECT_EQ(bool(svg.find_child_by_attribute("g", "id", "barriers")), show);
  }
}

// Marks of a drawing: one group per layer id, the transform back into its user units (a
// 2970 x 2100 viewBox on a 297 x 210 mm page: 10 units per mm), pens in the machine's colours.
TEST(MarksSvg, MarksOfADrawingNameTheirLayerAndTheWayBackIntoIt) {
  const std::string drawing =
      R"(<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="297mm" height="210mm" viewBox="0 0 2970 2100">)"
      R"(<g inkscape:groupmode="layer" id="back"><rect id="mask-a" x="100" y="100" width="500" height="400"/></g>)"
      R"(<g inkscape:groupmode="layer" id="front"><rect id="mask-b" x="1000" y="100" width="500" height="400"/></g></svg>)";
  const SvgLayout layout = svg_layout(drawing, "d.svg");
  EXPECT_DOUBLE_EQ(layout.a, 10);
  EXPECT_DOUBLE_EQ(layout.d, 10);
  EXPECT_EQ(layout.shape_ids, (std::vector<std::string>{"back", "front"}));
  Scene scene;
  scene.canvas_width = 297;
  scene.canvas_height = 210;
  std::vector<Mark> marks{straight_mark(0, 0.5), straight_mark(0.2, 0.2), straight_mark(0.4, 0.3)};
  marks[1].shape_index = marks[2].shape_index = 1;
  marks[1].pen = 2;
  marks[2].pen = 7;
  MarksSvgOptions options;
  options.layout = &layout;
  options.pen_colours = {{1, "#112233"}, {2, "#445566"}};
  std::ostringstream out;
  write_marks_svg(out, marks, scene, options);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(out.str().c_str())) << out.str();
  const pugi::xml_node g = doc.child("svg").find_child_by_attribute("g", "id", "marks");
  EXPECT_STREQ(g.attribute("data-burin-to-user-units").value(), "matrix(10,0,0,10,0,0)");
  std::vector<std::string> groups, fills;
  for (pugi::xml_node sub = g.child("g"); sub; sub = sub.next_sibling("g")) {
    groups.push_back(sub.attribute("data-burin-source").value());
    for (pugi::xml_node p = sub.child("path"); p; p = p.next_sibling("path"))
      fills.push_back(p.attribute("fill").value());
  }
  EXPECT_EQ(groups, (std::vector<std::string>{"back", "front"}));
  EXPECT_EQ(fills, (std::vector<std::string>{"#112233", "#445566", "#112233"}));  // 7: pen 1's
}

}  // namespace
}  // namespace burin
