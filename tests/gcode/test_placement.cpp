// Paper layout: real G-code and HP-GL written from placed plans, parsed back by the test's own
// readers, checked against the sheet's geometry worked out here from the profile's numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "burin/base/error.hpp"
#include "burin/gcode/dialect_writer.hpp"
#include "burin/gcode/placement.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/gcode/writers.hpp"
#include "burin/machine/machine_map.hpp"
#include "plan_fixtures.hpp"
#include "program_reader.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

struct Extent {
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  Vec2 centre() const { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
};

// Extent of everything the pen drew, in machine units, from the program text itself.
Extent drawn_extent(const std::vector<OutputLine>& lines, const MachineProfile& m) {
  std::vector<std::string> text;
  for (const OutputLine& l : lines) text.push_back(l.text);
  const test::ReadProgram r =
      m.dialect == Dialect::hpgl ? test::read_hpgl(text) : test::read_gcode(text, m);
  Extent e;
  for (const test::DrawnSegment& s : r.segments)
    for (Vec2 v : {s.a, s.b})
      e.x0 = std::min(e.x0, v.x), e.y0 = std::min(e.y0, v.y), e.x1 = std::max(e.x1, v.x),
      e.y1 = std::max(e.y1, v.y);
  return e;
}

// Straight marks of one width between random points of a box: their outline's box and their
// spines' box share a centre, so "ink centre" means the same thing to burin and to the test.
std::vector<Mark> random_strokes(test::Lcg& rng, BBox box, int n, double width) {
  std::vector<Mark> marks;
  for (int i = 0; i < n; ++i) {
    Mark m;
    const Vec2 a{box.x0 + rng.uniform() * box.width(), box.y0 + rng.uniform() * box.height()};
    const Vec2 b{box.x0 + rng.uniform() * box.width(), box.y0 + rng.uniform() * box.height()};
    m.points = {{a.x, a.y, width}, {b.x, b.y, width}};
    marks.push_back(m);
  }
  // The box's corners, so the ink box is the box itself.
  for (Vec2 c : {Vec2{box.x0, box.y0}, Vec2{box.x1, box.y1}}) {
    Mark m;
    m.points = {{c.x, c.y, width}, {c.x + (c.x == box.x0 ? 1 : -1), c.y, width}};
    marks.push_back(m);
  }
  return marks;
}

Plan placed_plan(const std::vector<Mark>& marks, const MachineProfile& m, const LayoutOptions& o,
                 Vec2 canvas) {
  return plan_marks(marks, m, PlanOptions{}, place_drawing(m, o, canvas, ink_box(marks)));
}

std::string refusal(const Plan& plan, const MachineProfile& m) {
  try {
    write_job(plan, m);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Placement, LandscapeDrawingOnPortraitA4PlotsUnderAuto) {
  const MachineProfile grbl = test::profile("");  // A4 portrait 210 x 297, top-left origin
  const MachineProfile hp = load_machine_profile("hp7475a");
  const std::vector<Mark> marks = test::hatching_marks(8, 10, 12, 12, 270, 186, false);
  for (const MachineProfile* m : {&grbl, &hp}) {
    LayoutOptions o;
    o.paper = "A4";
    const Plan plan = placed_plan(marks, *m, o, {297, 210});
    EXPECT_TRUE(plan.placement.turned_to_fit) << m->name;
    EXPECT_EQ(plan.placement.rotate, 90);
    EXPECT_NE(placement_summary(plan.placement).find("turned 90 degrees"), std::string::npos);
    const Extent e = drawn_extent(write_job(plan, *m), *m);
    const double unit = m->dialect == Dialect::hpgl ? kHpglUnitsPerMm : 1;
    if (m->dialect == Dialect::grbl) {
      // Top-left origin, y down: the sheet is 0..210 x 0..297 mm; the drawing's long side runs
      // along machine Y.
      EXPECT_GE(e.x0, 0);
      EXPECT_LE(e.x1, 210);
      EXPECT_GE(e.y0, 0);
      EXPECT_LE(e.y1, 297);
      EXPECT_GT(e.h(), e.w());
    } else {
      // The 7475A takes A4 sideways (window 11040 x 7721): the drawing lands the right way
      // round for the device, long side along device X, inside the hard clip.
      EXPECT_GE(e.x0, 0);
      EXPECT_LE(e.x1, 11040);
      EXPECT_GE(e.y0, 0);
      EXPECT_LE(e.y1, 7721);
      EXPECT_GT(e.w(), e.h());
    }
    EXPECT_GT(std::max(e.w(), e.h()) / unit, 260);
    // Forced upright it does not fit; the message says by how much and what would fit.
    o.orientation = Orientation::portrait;
    const std::string why = refusal(placed_plan(marks, *m, o, {297, 210}), *m);
    EXPECT_NE(why.find("exceeds paper A4"), std::string::npos) << why;
    EXPECT_NE(why.find("along x"), std::string::npos) << why;
    EXPECT_NE(why.find("it fits turned (--orientation landscape)"), std::string::npos) << why;
    EXPECT_NE(why.find("(--fit)"), std::string::npos) << why;
  }
}

// A 297 x 210 mm poster whose mark centre lines lie 0.1 mm inside the 7475A's A4 window when
// turned, while the marks' 0.5 mm widths hang 0.15 mm over it: the turn that plots under
// --orientation landscape is the one auto takes, not the upright one that misses by 87 mm.
TEST(Placement, AutoTakesTheTurnThatPlotsWhenTheInkOnlyBrushesTheWindow) {
  const MachineProfile hp = load_machine_profile("hp7475a");
  const PaperProfile a4 = hp.paper("A4");
  // The window, centred on the sheet (docs/profiles.md), in the canvas's frame once turned:
  // device X runs along the poster's long side.
  const double wx = double(a4.hpgl_x_max - a4.hpgl_x_min) / kHpglUnitsPerMm;
  const double wy = double(a4.hpgl_y_max - a4.hpgl_y_min) / kHpglUnitsPerMm;
  const double x0 = (297 - wx) / 2 + 0.1, x1 = (297 + wx) / 2 - 0.1;
  const double y0 = (210 - wy) / 2 + 0.1, y1 = (210 + wy) / 2 - 0.1;
  std::vector<Mark> marks;
  for (double y : {y0, (y0 + y1) / 2, y1}) {
    Mark m;
    m.points = {{x0, y, 0.5}, {x1, y, 0.5}};
    marks.push_back(m);
  }
  LayoutOptions landscape;
  landscape.orientation = Orientation::landscape;
  const Plan turned = placed_plan(marks, hp, landscape, {297, 210});
  ASSERT_EQ(refusal(turned, hp), "") << "the poster must plot turned";
  const Plan automatic = placed_plan(marks, hp, LayoutOptions{}, {297, 210});
  EXPECT_EQ(automatic.placement.rotate, 90);
  EXPECT_EQ(refusal(automatic, hp), "");
  const auto text = [&](const Plan& p) {
    std::vector<std::string> lines;
    for (const OutputLine& l : write_hpgl(p, hp)) lines.push_back(l.text);
    return lines;
  };
  EXPECT_EQ(text(automatic), text(turned));
  // Twice as large it fits neither way: the hint is the turned fit (about 0.5), above anything
  // upright could give (the window's short side over the poster's long side).
  for (Mark& m : marks)
    for (MarkPoint& q : m.points) q.x *= 2, q.y *= 2;
  const std::string why = refusal(placed_plan(marks, hp, LayoutOptions{}, {594, 420}), hp);
  const std::size_t at = why.find("scaled by ");
  ASSERT_NE(at, std::string::npos) << why;
  EXPECT_GT(std::stod(why.substr(at + 10)), 1.2 * wy / (2 * (x1 - x0))) << why;
}

// The sheet's centre in machine units, from the profile's definition (docs/profiles.md): the
// origin corner at machine zero with the axes into the sheet, flips negate, offsets add; HP-GL
// centres the sheet on its window.
Vec2 sheet_centre_in_machine(const MachineProfile& m, const PaperProfile& paper) {
  if (m.dialect == Dialect::hpgl)
    return {double(paper.hpgl_x_min + paper.hpgl_x_max) / 2,
            double(paper.hpgl_y_min + paper.hpgl_y_max) / 2};
  return {(m.flip_x ? -1 : 1) * paper.width / 2 + m.offset_x,
          (m.flip_y ? -1 : 1) * paper.height / 2 + m.offset_y};
}

TEST(Placement, CentredInkSitsOnTheSheetCentreForEveryDialectAndOrigin) {
  std::vector<std::pair<MachineProfile, std::string>> machines;
  machines.push_back({test::profile(""), "A4"});  // top-left, y down
  machines.push_back({test::profile("origin = \"bottom-left\"\n"), "A4"});
  machines.push_back({test::profile("origin = \"bottom-right\"\nflip_x = true\n"), "A4"});
  machines.push_back({test::profile("origin = \"top-right\"\noffset_y = 15\n"), "A4"});
  const MachineProfile hp = load_machine_profile("hp7475a"),
                       roland = load_machine_profile("roland-dxy1300");
  for (const char* paper : {"A4", "A4-landscape", "A3"}) machines.push_back({hp, paper});
  for (const char* paper : {"A3-landscape", "A4", "Letter"}) machines.push_back({roland, paper});
  test::Lcg rng(11);
  for (const auto& [m, paper] : machines)
    for (int trial = 0; trial < 6; ++trial) {
      // Ink somewhere off-centre on a random canvas that fits the sheet either way round.
      const Vec2 canvas{60 + 130 * rng.uniform(), 60 + 130 * rng.uniform()};
      const double w = 10 + 0.4 * canvas.x * rng.uniform(), h = 10 + 0.4 * canvas.y * rng.uniform();
      const double x0 = rng.uniform() * (canvas.x - w), y0 = rng.uniform() * (canvas.y - h);
      const std::vector<Mark> marks = random_strokes(rng, {x0, y0, x0 + w, y0 + h}, 12, 0.3);
      LayoutOptions o;
      o.paper = paper;
      o.centre = Centring::ink;
      o.rotate = trial % 4 * 90;
      const Plan plan = placed_plan(marks, m, o, canvas);
      const Extent e = drawn_extent(write_job(plan, m), m);
      const Vec2 want = sheet_centre_in_machine(m, m.paper(paper));
      const double tolerance = 0.5 * (m.dialect == Dialect::hpgl ? kHpglUnitsPerMm : 1);
      EXPECT_NEAR(e.centre().x, want.x, tolerance) << m.name << " " << paper << " " << trial;
      EXPECT_NEAR(e.centre().y, want.y, tolerance) << m.name << " " << paper << " " << trial;
    }
}

TEST(Placement, CentredCanvasPutsTheCanvasCentreOnTheSheetCentre) {
  const MachineProfile m = test::profile("");
  for (int rotate : {0, 90, 180, 270}) {
    LayoutOptions o;
    o.centre = Centring::canvas;
    o.rotate = rotate;
    o.margin_set = true;
    o.margin = {10, 10, 10, 10};
    const Placement p = place_drawing(m, o, {120, 80}, BBox{0, 0, 1, 1});
    const Vec2 c = p.apply(Vec2{60, 40});
    EXPECT_NEAR(c.x, 105, 1e-9);
    EXPECT_NEAR(c.y, 148.5, 1e-9);
  }
}

// Counter-clockwise as seen on the sheet: a stroke drawn rightwards goes up the sheet. On a
// top-left y-down GRBL machine that is -Y; on the 7475A with A4-landscape (y up) it is +Y.
TEST(Placement, RotateTurnsCounterClockwiseOnTheSheet) {
  Mark right;
  right.points = {{50, 50, 0.3}, {90, 50, 0.3}};
  LayoutOptions o;
  o.rotate = 90;
  o.centre = Centring::canvas;
  const MachineProfile grbl = test::profile("");
  const MachineProfile hp = load_machine_profile("hp7475a");
  for (const MachineProfile* m : {&grbl, &hp}) {
    o.paper = m == &hp ? "A4-landscape" : "A4";
    const Plan plan = placed_plan({right}, *m, o, {100, 100});
    std::vector<std::string> text;
    for (const OutputLine& l : write_job(plan, *m)) text.push_back(l.text);
    const test::ReadProgram r = m == &hp ? test::read_hpgl(text) : test::read_gcode(text, *m);
    ASSERT_EQ(r.segments.size(), 1u) << m->name;
    const Vec2 d = r.segments[0].b - r.segments[0].a;
    const double unit = m == &hp ? kHpglUnitsPerMm : 1;
    EXPECT_NEAR(std::abs(d.y) / unit, 40, 0.05) << m->name;
    EXPECT_NEAR(d.x / unit, 0, 0.05) << m->name;
    // The planner may draw the stroke either way; its ends tell which way "right" went.
    const Vec2 start = plan.placement.apply(Vec2{50, 50}), end = plan.placement.apply(Vec2{90, 50});
    EXPECT_LT(end.y, start.y);  // up the sheet (paper mm, y down)
  }
}

TEST(Placement, FitKeepsTheAspectRatioAndTheMargins) {
  const MachineProfile grbl = parse_machine_profile(
      "[machine]\nname = \"big\"\ntravel_x = 1000\ntravel_y = 1000\n[[pen]]\nnumber = 1\n"
      "nib_width = 0.3\n",
      "big.toml");
  test::Lcg rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    const Vec2 canvas{50 + 1400 * rng.uniform(), 50 + 1400 * rng.uniform()};
    // Hair-thin strokes along the canvas edges: one pass each at any scale, spines on the edges.
    std::vector<Mark> marks;
    const Vec2 corners[] = {{0, 0}, {canvas.x, 0}, {canvas.x, canvas.y}, {0, canvas.y}, {0, 0}};
    for (int k = 0; k < 4; ++k) {
      Mark m;
      m.points = {{corners[k].x, corners[k].y, 0.001}, {corners[k + 1].x, corners[k + 1].y, 0.001}};
      marks.push_back(m);
    }
    LayoutOptions o;
    const char* papers[] = {"A4", "Letter", "A3-landscape", "B5", "300x200mm"};
    o.paper = papers[trial % 5];
    o.fit = true;
    o.margin_set = true;
    o.margin = {30 * rng.uniform(), 30 * rng.uniform(), 30 * rng.uniform(), 30 * rng.uniform()};
    const Plan plan = placed_plan(marks, grbl, o, canvas);
    const PaperProfile paper = grbl.paper(o.paper);
    const Extent e = drawn_extent(write_gcode(plan, grbl), grbl);  // top-left: machine = sheet
    const double grid = 2e-3;                                      // mm: 3 decimals, both ends
    EXPECT_GE(e.x0, o.margin.left - grid) << trial;
    EXPECT_GE(e.y0, o.margin.top - grid) << trial;
    EXPECT_LE(e.x1, paper.width - o.margin.right + grid) << trial;
    EXPECT_LE(e.y1, paper.height - o.margin.bottom + grid) << trial;
    const bool turned = plan.placement.rotate % 180 != 0;
    const double drawn_aspect = e.w() / e.h(),
                 canvas_aspect = turned ? canvas.y / canvas.x : canvas.x / canvas.y;
    EXPECT_NEAR(drawn_aspect / canvas_aspect, 1, 1e-4) << trial;
    // As large as it can be: centred on the margin box, it touches it on one axis at least.
    const double room_x = paper.width - o.margin.left - o.margin.right,
                 room_y = paper.height - o.margin.top - o.margin.bottom;
    const double gap_x = room_x - e.w(), gap_y = room_y - e.h();
    EXPECT_GE(std::max(gap_x, gap_y), -grid) << trial;
    const double cx = (o.margin.left + paper.width - o.margin.right) / 2,
                 cy = (o.margin.top + paper.height - o.margin.bottom) / 2;
    EXPECT_NEAR(e.centre().x, cx, grid);
    EXPECT_NEAR(e.centre().y, cy, grid);
    EXPECT_LT(std::min(gap_x, gap_y), 2 * grid + 1e-9)
        << trial << ": the fit leaves room on both axes";
    // Turned only when that makes it larger.
    const double straight = std::min(room_x / canvas.x, room_y / canvas.y),
                 across = std::min(room_x / canvas.y, room_y / canvas.x);
    EXPECT_EQ(turned, across > straight * (1 + 1e-9)) << trial;
  }
}

TEST(Placement, RolandTakesACentredA4LandscapeDrawing) {
  const MachineProfile roland = load_machine_profile("roland-dxy1300");  // A3-landscape
  // An Inkscape A4-landscape page drawn nearly to its edges.
  const std::vector<Mark> marks = test::hatching_marks(10, 12, 3, -7, 280, 220, false);  // y 4..207
  LayoutOptions o;
  const std::string why = refusal(placed_plan(marks, roland, o, {297, 210}), roland);
  EXPECT_NE(why.find("along device Y"), std::string::npos) << why;
  EXPECT_NE(why.find("centred (--center)"), std::string::npos) << why;
  o.centre = Centring::canvas;
  const Plan plan = placed_plan(marks, roland, o, {297, 210});
  const Extent e = drawn_extent(write_hpgl(plan, roland), roland);
  const PaperProfile& sheet = roland.paper("A3-landscape");
  EXPECT_GE(e.x0, sheet.hpgl_x_min);
  EXPECT_LE(e.x1, sheet.hpgl_x_max);
  EXPECT_GE(e.y0, sheet.hpgl_y_min);
  EXPECT_LE(e.y1, sheet.hpgl_y_max);
  EXPECT_GT(e.w(), e.h());  // landscape on the landscape sheet: not turned
  EXPECT_EQ(plan.placement.rotate, 0);
}

TEST(Placement, A420x297SceneUsesTheA3OfAPortraitBed) {
  const MachineProfile z = load_machine_profile("grbl-z-axis");  // A3 297 x 420, bed 310 x 430
  const std::vector<Mark> marks = test::hatching_marks(6, 6, 10, 10, 400, 277, false);
  LayoutOptions o;
  o.paper = "A3";
  const Plan plan = placed_plan(marks, z, o, {420, 297});
  EXPECT_EQ(plan.placement.rotate, 90);
  const Extent e = drawn_extent(write_gcode(plan, z), z);
  EXPECT_GE(e.x0, 0);
  EXPECT_LE(e.x1, 297);
  EXPECT_GE(e.y0, 0);
  EXPECT_LE(e.y1, 420);
}

TEST(Placement, ScaleAndOffsetMoveTheInkByExactlyThatMuch) {
  const MachineProfile m = test::profile("origin = \"bottom-left\"\n");
  Mark one;
  one.points = {{20, 30, 0.3}, {60, 30, 0.3}};
  LayoutOptions o;
  o.scale = 0.5;
  o.offset = {7, 11};
  const Plan plan = placed_plan({one}, m, o, {100, 100});
  const Extent e = drawn_extent(write_gcode(plan, m), m);
  // Scene x 20..60 at 0.5 -> 10..30, +7; y 30 -> 15 +11 = 26 mm down the sheet: bottom-left
  // machine Y = 297 - 26.
  EXPECT_NEAR(e.x0, 17, 1e-3);
  EXPECT_NEAR(e.x1, 37, 1e-3);
  EXPECT_NEAR(e.y0, 271, 1e-3);
  EXPECT_NEAR(e.y1, 271, 1e-3);
}

TEST(Placement, MarginsRefuseInkInsideThemAndSayWhich) {
  const MachineProfile m = test::profile("");
  Mark near_edge;
  near_edge.points = {{150, 100, 0.3}, {195, 100, 0.3}};  // hangs from the margin: 160..205
  LayoutOptions o;
  o.orientation = Orientation::portrait;  // (auto would turn it: the ink fits only turned)
  o.margin_set = true;
  o.margin = {10, 10, 10, 10};
  const std::string why = refusal(placed_plan({near_edge}, m, o, {210, 297}), m);
  EXPECT_NE(why.find("enters the margins"), std::string::npos) << why;
  EXPECT_NE(why.find("--center"), std::string::npos) << why;
  // The profile's own margin applies when no option is given.
  const MachineProfile with = parse_machine_profile(
      "[machine]\nname = \"m\"\ntravel_x = 300\ntravel_y = 320\n[[paper]]\nname = \"A4\"\n"
      "width = 210\nheight = 297\nmargin = [12, \"1 cm\", 8, 6]\n",
      "m.toml");
  const Placement p = place_drawing(with, LayoutOptions{}, {100, 100}, BBox{0, 0, 10, 10});
  EXPECT_DOUBLE_EQ(p.margins.top, 12);
  EXPECT_DOUBLE_EQ(p.margins.right, 10);
  EXPECT_DOUBLE_EQ(p.margins.bottom, 8);
  EXPECT_DOUBLE_EQ(p.margins.left, 6);
  EXPECT_NEAR(p.apply(Vec2{0, 0}).x, 6, 1e-12);  // the canvas hangs from the margin corner
  EXPECT_NEAR(p.apply(Vec2{0, 0}).y, 12, 1e-12);
  EXPECT_THROW(parse_machine_profile("[[paper]]\nname = \"A4\"\nmargin = [1, 2]\n", "x.toml"),
               InputError);
  EXPECT_THROW(parse_machine_profile("[[paper]]\nname = \"A4\"\nmargin = 200\n", "x.toml"),
               InputError);
}

TEST(Placement, ContradictoryOptionsNameTheOption) {
  const MachineProfile m = test::profile("");
  auto option_of = [&](const LayoutOptions& o) -> std::string {
    try {
      place_drawing(m, o, {100, 100}, BBox{0, 0, 10, 10});
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  LayoutOptions o;
  o.rotate = 45;
  EXPECT_NE(option_of(o).find("--rotate"), std::string::npos);
  o = LayoutOptions{};
  o.scale = -1;
  EXPECT_NE(option_of(o).find("--scale"), std::string::npos);
  o = LayoutOptions{};
  o.fit = true, o.scale = 2;
  EXPECT_NE(option_of(o).find("--fit"), std::string::npos);
  o = LayoutOptions{};
  o.rotate = 90, o.orientation = Orientation::landscape;
  EXPECT_NE(option_of(o).find("--orientation"), std::string::npos);
  o = LayoutOptions{};
  o.margin_set = true, o.margin = {150, 0, 150, 0};
  EXPECT_NE(option_of(o).find("--margin"), std::string::npos);
  o = LayoutOptions{};
  o.paper = "A11";
  EXPECT_NE(option_of(o).find("paper \"A11\""), std::string::npos);
}

TEST(PaperSizes, IsoSeriesFollowTheirDefinitionAndUsSizesAreInches) {
  // ISO 216: A0 is 1 m^2 with sides in ratio sqrt 2, each next size halves the long side
  // (rounded down to the mm); B(n) is the geometric mean of A(n) and A(n-1).
  for (int n = 0; n <= 10; ++n) {
    const auto a = standard_paper("A" + std::to_string(n));
    ASSERT_TRUE(a) << n;
    EXPECT_LT(a->width, a->height);
    EXPECT_NEAR(a->height / a->width, std::sqrt(2.0), 0.03) << n;
    EXPECT_NEAR(a->width * a->height / 1e6, std::pow(0.5, n), 0.04 * std::pow(0.5, n)) << n;
    if (n > 0) {
      const auto bigger = standard_paper("A" + std::to_string(n - 1));
      EXPECT_EQ(a->height, bigger->width) << n;
      const auto b = standard_paper("b" + std::to_string(n));
      ASSERT_TRUE(b) << n;
      EXPECT_NEAR(b->width, std::sqrt(a->width * bigger->width), 1.0) << n;
    }
    const auto turned = standard_paper("A" + std::to_string(n) + "-Landscape");
    ASSERT_TRUE(turned);
    EXPECT_EQ(turned->width, a->height);
    EXPECT_EQ(turned->height, a->width);
  }
  const auto letter = standard_paper("Letter");
  EXPECT_NEAR(letter->width, 8.5 * 25.4, 1e-9);
  EXPECT_NEAR(letter->height, 11 * 25.4, 1e-9);
  EXPECT_NEAR(standard_paper("legal")->height, 14 * 25.4, 1e-9);
  EXPECT_NEAR(standard_paper("Tabloid")->height, 17 * 25.4, 1e-9);
  EXPECT_NEAR(standard_paper("Ledger")->width, 17 * 25.4, 1e-9);
  const auto custom = standard_paper("300x212.5mm");
  ASSERT_TRUE(custom);
  EXPECT_EQ(custom->width, 300);
  EXPECT_EQ(custom->height, 212.5);
  for (const char* bad : {"A11", "300x200", "x200mm", "0x200mm", "300x200mmm", "A4-sideways"})
    EXPECT_FALSE(standard_paper(bad)) << bad;
}

TEST(PaperSizes, HpglSheetsBorrowTheWindowOfTheSlotThatHoldsThem) {
  const MachineProfile hp = load_machine_profile("hp7475a");
  const PaperProfile a5 = hp.paper("A5");  // the A4 slot holds it
  EXPECT_EQ(a5.hpgl_x_max, hp.paper("A4").hpgl_x_max);
  EXPECT_TRUE(a5.hpgl_rotate);                                 // portrait sheet, landscape window
  const PaperProfile tabloid = hp.paper("Tabloid-landscape");  // needs the A3 slot
  EXPECT_EQ(tabloid.hpgl_x_max, hp.paper("A3").hpgl_x_max);
  EXPECT_FALSE(tabloid.hpgl_rotate);
  EXPECT_THROW(hp.paper("Z9"), InputError);
}

}  // namespace
}  // namespace burin::gcode
