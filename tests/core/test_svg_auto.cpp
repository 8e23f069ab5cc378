// Auto mode: any drawing as painted. Fills become hatching shapes (fill rule, clip path, paint
// order, tone through the coverage model), strokes pen lines (dashes, width, covered parts cut),
// colours map to the nearest pen, hidden objects and white fills draw nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "burin/base/error.hpp"
#include "burin/core/fields.hpp"
#include "burin/core/hatch.hpp"
#include "burin/core/mask_boolean.hpp"
#include "burin/core/svg_import.hpp"
#include "burin/core/tone.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

constexpr double kPi = std::numbers::pi;

std::string page(const std::string& body, const std::string& root_attrs = "") {
  return R"S(<?xml version="1.0"?><svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="100mm" height="100mm" viewBox="0 0 100 100" )S" +
         root_attrs + ">" + body + "</svg>";
}

Scene auto_scene(const std::string& body, SvgImportOptions o = {}) {
  o.mode = SvgMode::automatic;
  return parse_svg_scene(page(body), "a.svg", o);
}

std::string error_of(const std::string& body) {
  try {
    auto_scene(body);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

double area(const HatchingShape& s) {
  return mask_area(s.mask);
}

double line_length(const Polyline& p) {
  double sum = 0;
  for (std::size_t i = 1; i < p.size(); ++i) sum += distance(p[i - 1], p[i]);
  return sum;
}

// Outer square wound one way, inner square wound either way: a letter's hole under nonzero
// only when the hole runs against the outline; evenodd always.
TEST(FillRegion, NonzeroKeepsHolesWoundAgainstTheOutline) {
  const Polyline outer{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Polyline against{{3, 3}, {3, 7}, {7, 7}, {7, 3}};
  const Polyline along{{3, 3}, {7, 3}, {7, 7}, {3, 7}};
  EXPECT_NEAR(mask_area(fill_region({outer, against}, FillRule::nonzero)), 84, 1e-9);
  EXPECT_NEAR(mask_area(fill_region({outer, along}, FillRule::nonzero)), 100, 1e-9);
  EXPECT_NEAR(mask_area(fill_region({outer, along}, FillRule::evenodd)), 84, 1e-9);
  EXPECT_NEAR(mask_area(fill_region({outer, against}, FillRule::evenodd)), 84, 1e-9);
}

// Path > Combine of two overlapping squares: nonzero paints the union, evenodd leaves the
// overlap out.
TEST(FillRegion, CrossingSubpathsFollowTheRule) {
  const Polyline a{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Polyline b{{5, 5}, {15, 5}, {15, 15}, {5, 15}};
  EXPECT_NEAR(mask_area(fill_region({a, b}, FillRule::nonzero)), 175, 1e-9);
  EXPECT_NEAR(mask_area(fill_region({a, b}, FillRule::evenodd)), 150, 1e-9);
  const Polyline b_reversed{{5, 5}, {5, 15}, {15, 15}, {15, 5}};  // winding +1 and -1 cancel
  EXPECT_NEAR(mask_area(fill_region({a, b_reversed}, FillRule::nonzero)), 150, 1e-9);
}

TEST(FillRegion, SelfCrossingSubpathIsNamed) {
  const Polyline bow{{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  EXPECT_THROW(fill_region({bow}, FillRule::nonzero), std::invalid_argument);
  EXPECT_TRUE(fill_region({{{0, 0}, {5, 5}, {10, 10}}}, FillRule::nonzero).empty());
}

TEST(SvgAuto, DetectsLayersOnlyWhenPathsAreLabelled) {
  EXPECT_FALSE(svg_uses_layers(page(R"S(<rect x="1" y="1" width="5" height="5"/>)S")));
  EXPECT_TRUE(svg_uses_layers(page(
      R"S(<g inkscape:groupmode="layer"><rect id="x" inkscape:label="mask" x="1" y="1" width="5" height="5"/></g>)S")));
  // A <mask> element in defs is no burin layer.
  EXPECT_FALSE(svg_uses_layers(page(
      R"S(<defs><mask id="mask1"><rect id="mask-r" width="2" height="2"/></mask></defs><rect x="1" y="1" width="5" height="5"/>)S")));
  const Scene s =
      parse_svg_scene(page(R"S(<rect x="10" y="10" width="50" height="50"/>)S"), "a.svg");
  EXPECT_FALSE(s.shapes.empty());  // detect: no layers, so auto
}

TEST(SvgAuto, LetterHoleAndEvenOddCombineFromTheDocument) {
  // An "O" as Inkscape writes text converted to a path: outline and counter wound apart.
  const Scene letter = auto_scene(
      R"S(<path id="O" d="M10 10 H60 V60 H10 Z M20 20 V50 H50 V20 Z" style="fill:#000000"/>)S");
  ASSERT_FALSE(letter.shapes.empty());
  EXPECT_NEAR(area(letter.shapes[0]), 2500 - 900, 1e-6);
  const Scene combined = auto_scene(
      R"S(<path d="M10 10 H60 V60 H10 Z M20 20 H50 V50 H20 Z" fill="black" fill-rule="evenodd"/>)S");
  EXPECT_NEAR(area(combined.shapes[0]), 2500 - 900, 1e-6);
  const Scene nonzero =
      auto_scene(R"S(<path d="M10 10 H60 V60 H10 Z M20 20 H50 V50 H20 Z" fill="black"/>)S");
  EXPECT_NEAR(area(nonzero.shapes[0]), 2500, 1e-6);
}

TEST(SvgAuto, HiddenObjectsDrawNothing) {
  const Scene s = auto_scene(
      R"S(<rect x="0" y="0" width="9" height="9" style="display:none"/>
         <rect x="10" y="0" width="9" height="9" visibility="hidden"/>
         <g opacity="0"><rect x="20" y="0" width="9" height="9"/></g>
         <rect x="30" y="0" width="9" height="9" fill-opacity="0"/>
         <rect x="40" y="0" width="9" height="9" fill="none" stroke="none"/>
         <g visibility="hidden"><rect id="shown" x="50" y="0" width="9" height="9" visibility="visible"/></g>)S");
  ASSERT_FALSE(s.shapes.empty());
  for (const HatchingShape& sh : s.shapes)
    EXPECT_EQ(sh.name.substr(0, 5), "shown");  // and "shown#1"...
  EXPECT_TRUE(s.lines.empty());
}

TEST(SvgAuto, ToneFollowsLightnessAndOpacity) {
  const tone::Settings pen;  // the default 0.3 mm nib of the default black pen
  for (const auto& [style, darkness] : std::vector<std::pair<std::string, double>>{
           {"fill:#808080", 1 - 128 / 255.0},
           {"fill:#000000;fill-opacity:0.25", 0.25},
           {"fill:#404040;opacity:0.5", 0.5 * (1 - 64 / 255.0)}}) {
    const Scene s =
        auto_scene(R"S(<rect x="10" y="10" width="80" height="80" style=")S" + style + "\"/>");
    ASSERT_FALSE(s.shapes.empty()) << style;
    const tone::Hatch expect = tone::hatch_for(darkness, pen);
    EXPECT_EQ(int(s.shapes.size()), expect.layers) << style;
    EXPECT_NEAR(s.shapes[0].spacing.values[0], expect.spacing, 1e-9) << style;
    EXPECT_NEAR(s.shapes[0].width.values[0], expect.width, 1e-9) << style;
  }
  EXPECT_TRUE(auto_scene(R"S(<rect x="10" y="10" width="80" height="80" fill="#ffffff"/>)S")
                  .shapes.empty());
}

TEST(SvgAuto, WhiteFillStillCoversWhatIsBelow) {
  const Scene s = auto_scene(R"S(<rect id="back" x="0" y="0" width="100" height="100" fill="#000"/>
                                <rect id="paper" x="25" y="25" width="50" height="50" fill="white"/>)S");
  ASSERT_EQ(s.shapes.size(), std::size_t(tone::layers_for(1.0, {})));
  for (const HatchingShape& sh : s.shapes) EXPECT_NEAR(area(sh), 10000 - 2500, 1e-6);
}

TEST(SvgAuto, AFillFarLargerThanThePageKeepsABoundedFieldGrid) {
  // Found by fuzz_svg_import: a fill kilometres wide asked for billions of field cells.
  const Scene s = auto_scene(R"S(<rect x="0" y="0" width="9e9" height="9e7" fill="#444"/>)S");
  ASSERT_FALSE(s.shapes.empty());
  for (const HatchingShape& sh : s.shapes) {
    EXPECT_LE(sh.cols, kMaxFieldCellsPerSide);
    EXPECT_LE(sh.rows, kMaxFieldCellsPerSide);
    EXPECT_GE(sh.rows, 1);
  }
}

TEST(SvgAuto, ClipPathCutsTheFill) {
  const Scene s = auto_scene(
      R"S(<defs><clipPath id="c"><circle cx="50" cy="50" r="20"/></clipPath></defs>
         <g transform="translate(5,0)"><rect x="0" y="0" width="100" height="100" fill="#000" clip-path="url(#c)"/></g>)S");
  ASSERT_FALSE(s.shapes.empty());
  EXPECT_NEAR(area(s.shapes[0]), kPi * 400, 0.01 * kPi * 400);
  // The clip is in the user space of the element that names it: centred at x = 55.
  EXPECT_NEAR((s.shapes[0].bbox.x0 + s.shapes[0].bbox.x1) / 2, 55, 0.05);
}

TEST(SvgAuto, GradientBecomesAToneField) {
  const Scene s = auto_scene(
      R"S(<defs><linearGradient id="g"><stop offset="0" stop-color="#000"/><stop offset="1" stop-color="#fff"/></linearGradient></defs>
         <rect x="0" y="40" width="100" height="20" fill="url(#g)"/>)S");
  ASSERT_FALSE(s.shapes.empty());
  const HatchingShape& sh = s.shapes[0];
  const tone::Settings pen;
  // Left (dark) cells are hatched denser than right (light) ones; the marks' width is the
  // model's (the refinement moves only the spacing).
  const int row = sh.rows / 2;
  const double left = sh.spacing.at(0, row), right = sh.spacing.at(sh.cols - 1, row);
  EXPECT_LT(left, right);
  const double t_left = 1 - (sh.cell_centre(0, row).x / 100);
  EXPECT_DOUBLE_EQ(sh.width.at(0, row), tone::hatch_for(t_left, pen).width);
  EXPECT_DOUBLE_EQ(sh.width.at(sh.cols - 1, row), tone::hatch_for(0.5 / sh.cols, pen).width);
}

// Ink the marks of each layer lay in 10 mm bands across x (segment length x the nib the
// planner draws: a mark with no width at all would be drawn as its spine), layers crossing.
std::vector<double> band_coverage(const Scene& s, double y0, double y1) {
  std::vector<std::vector<double>> per_layer(s.shapes.size(), std::vector<double>(10, 0.0));
  for (const Mark& m : hatch_scene(s, {})) {
    bool any = false;
    for (const MarkPoint& p : m.points) any = any || p.width > 0;
    for (std::size_t j = 0; j + 1 < m.points.size(); ++j) {
      const MarkPoint &a = m.points[j], &b = m.points[j + 1];
      const double w = std::max(a.width, b.width);
      if (any && !(w > 0)) continue;
      const double x = (a.x + b.x) / 2;
      per_layer[std::size_t(m.shape_index)][std::size_t(std::clamp(int(x / 10), 0, 9))] +=
          std::hypot(b.x - a.x, b.y - a.y) * 0.3 / (10 * (y1 - y0));
    }
  }
  std::vector<double> out(10, 0.0);
  for (std::size_t band = 0; band < 10; ++band) {
    double white = 1;
    for (const std::vector<double>& layer : per_layer) white *= 1 - std::min(1.0, layer[band]);
    out[band] = 1 - white;
  }
  return out;
}

// The spacing changes along the marks of a ramp hatched at 45 degrees, where the engine packs
// marks closer than the field asks; upper crosshatch layers are absent (width 0) where the
// tone needs fewer. The ink laid must still follow the ramp.
TEST(SvgAuto, GradientInkFollowsTheRamp) {
  const Scene s = auto_scene(
      R"S(<defs><linearGradient id="g"><stop offset="0" stop-color="#000"/><stop offset="1" stop-color="#fff"/></linearGradient></defs>
         <rect x="0" y="10" width="100" height="80" fill="url(#g)"/>)S");
  const std::vector<double> got = band_coverage(s, 10, 90);
  double sum = 0;
  for (std::size_t band = 1; band + 1 < got.size(); ++band) {
    const double tone = 1 - (double(band) + 0.5) / 10;
    std::printf("band %zu: tone %.3f ink %.3f\n", band, tone, got[band]);
    EXPECT_NEAR(got[band], tone, 0.08) << "band " << band;
    sum += got[band] - tone;
  }
  EXPECT_NEAR(sum / 8, 0, 0.03);
}

TEST(SvgAuto, StrokesBecomePenLinesWithDashesAndWidth) {
  const Scene s = auto_scene(
      R"S(<g transform="scale(2)"><path id="d" d="M5 5 H45" stroke="#000" stroke-width="0.5" fill="none" stroke-dasharray="2 3" stroke-dashoffset="1"/></g>)S");
  ASSERT_FALSE(s.lines.empty());
  EXPECT_DOUBLE_EQ(s.lines[0].width, 1.0);  // 0.5 user units at scale 2
  // 80 mm at a 10 mm period starting 2 mm into the 4 mm dash: 2 mm, then 7 dashes of 4, then
  // the last 2 mm gap... every dash at most 4 mm long.
  double ink = 0;
  for (const PenLine& l : s.lines) {
    EXPECT_LE(line_length(l.points), 4 + 1e-9);
    ink += line_length(l.points);
  }
  EXPECT_NEAR(ink, 2 + 7 * 4 + 2, 1e-6);
  const std::vector<Mark> marks = hatch_scene(s, {});
  ASSERT_EQ(marks.size(), s.lines.size());
  EXPECT_DOUBLE_EQ(marks[0].points[0].width, 1.0);
}

TEST(SvgAuto, FillsPaintedLaterCoverStrokes) {
  const Scene s = auto_scene(
      R"S(<path d="M0 50 H100" stroke="#000" stroke-width="0.3"/>
         <rect x="40" y="40" width="20" height="20" fill="#000"/>)S");
  double ink = 0;
  for (const PenLine& l : s.lines) ink += line_length(l.points);
  EXPECT_NEAR(ink, 80, 1e-6);
}

// Paint order: a stroke is painted over the fills before it (its own fill included), so their
// hatching stops at the stroke's outer edge; a fill painted after the stroke is not cut.
TEST(SvgAuto, StrokesCoverTheFillsPaintedBeforeThem) {
  const Scene s = auto_scene(
      R"S(<rect id="under" x="10" y="10" width="60" height="60" fill="#000"/>
         <path id="bar" d="M0 40 H100" fill="none" stroke="#fff" stroke-width="4"/>
         <rect id="framed" x="20" y="75" width="60" height="20" fill="#000" stroke="#000" stroke-width="2"/>
         <rect id="over" x="40" y="30" width="10" height="20" fill="#000"/>)S");
  double under = 0, framed = 0, over = 0;
  for (const HatchingShape& sh : s.shapes) {
    (sh.name == "under" ? under : sh.name == "framed" ? framed : over) = area(sh);
    if (sh.name == "under") {
      for (const Polyline& c : sh.mask)
        for (Vec2 p : c) EXPECT_FALSE(std::abs(p.y - 40) < 2 - 1e-3) << p.x << "," << p.y;
    }
  }
  // 60 x 60 minus the 4 mm band across it, minus what "over" covers above the band.
  EXPECT_NEAR(under, 3600 - 60 * 4 - 10 * 16, 0.5);
  // Inside its own stroke's inner half: 58 x 18.
  EXPECT_NEAR(framed, 58 * 18, 0.5);
  EXPECT_NEAR(over, 200, 1e-6);  // painted after the bar: whole
  for (const Mark& m : hatch_scene(s, {})) {
    if (m.shape != "under") continue;
    for (const MarkPoint& p : m.points) EXPECT_GE(std::abs(p.y - 40), 2 - 1e-3);
  }
}

TEST(SvgAuto, ColoursMapToTheNearestPenWithAWarningWhenNoneIsNear) {
  SvgImportOptions o;
  o.pens = {{1, "black", "#000000", 0.3}, {2, "red", "#c0392b", 0.5}};
  const Scene s = auto_scene(
      R"S(<rect x="0" y="0" width="40" height="40" fill="#ff0000"/>
         <rect x="50" y="0" width="40" height="40" fill="#777777"/>
         <path d="M0 90 H100" stroke="#0000ff" stroke-width="1"/>)S",
      o);
  ASSERT_FALSE(s.shapes.empty());
  EXPECT_EQ(s.shapes.front().pen, 2);
  EXPECT_EQ(s.shapes.back().pen, 1);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("#0000ff"), std::string::npos) << s.warnings[0];
}

TEST(SvgAuto, DirectionPerObjectAndDocument) {
  const Scene s = parse_svg_scene(
      page(
          R"S(<rect x="0" y="0" width="40" height="40"/><rect x="50" y="0" width="40" height="40" data-burin-angle="0"/>
              <rect x="0" y="50" width="90" height="10" inkscape:label="bar angle=long-axis"/>)S",
          R"S(data-burin-angle="90")S"),
      "a.svg");
  ASSERT_GE(s.shapes.size(), 3u);
  auto angle_of = [](const HatchingShape& sh) {
    const Tensor t = sh.direction.values[0];
    return std::atan2(2 * t.xy, t.xx - t.yy) / 2;  // radians, y down
  };
  auto first_named = [&](const std::string& name) -> const HatchingShape& {
    for (const HatchingShape& sh : s.shapes)
      if (sh.name == name) return sh;
    return s.shapes.front();
  };
  EXPECT_NEAR(std::abs(angle_of(s.shapes[0])), kPi / 2, 1e-9);  // the document's 90
  EXPECT_NEAR(angle_of(first_named("bar angle=long-axis")), 0, 1e-6);
}

TEST(SvgAuto, TextAndBrokenReferencesAreOneClearMessage) {
  const std::string text = error_of(R"S(<text id="t1">A</text><text id="t2">B</text>)S");
  EXPECT_NE(text.find("element \"t1\""), std::string::npos) << text;
  EXPECT_NE(text.find("Path > Object to Path"), std::string::npos) << text;
  EXPECT_NE(text.find("1 more"), std::string::npos) << text;
  EXPECT_NE(error_of(R"S(<use xlink:href="#nowhere"/>)S").find("not in the document"),
            std::string::npos);
  EXPECT_NE(error_of(R"S(<rect width="5" height="5" clip-path="url(#none)"/>)S").find("clipPath"),
            std::string::npos);
  EXPECT_NE(error_of(R"S(<path id="bow" d="M0 0 L10 10 L10 0 L0 10 Z"/>)S").find("Path > Union"),
            std::string::npos);
}

TEST(SvgAuto, ClonesAreResolved) {
  const Scene s = auto_scene(
      R"S(<rect id="r" x="0" y="0" width="20" height="20" fill="#000"/><use xlink:href="#r" x="50" y="0"/>)S");
  ASSERT_GE(s.shapes.size(), 2u);
  double x_max = 0;
  for (const HatchingShape& sh : s.shapes) x_max = std::max(x_max, sh.bbox.x1);
  EXPECT_NEAR(x_max, 70, 1e-9);
}

}  // namespace
}  // namespace burin::test
