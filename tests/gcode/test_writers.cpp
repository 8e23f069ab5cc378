#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "burin/base/error.hpp"
#include "burin/base/number_format.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/gcode/writers.hpp"
#include "burin/machine/machine_map.hpp"
#include "plan_fixtures.hpp"
#include "program_reader.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

std::vector<std::string> texts(const std::vector<OutputLine>& lines) {
  std::vector<std::string> out;
  for (const OutputLine& l : lines) out.push_back(l.text);
  return out;
}

// Every pen-down segment of the plan (connectors included), as machine coordinates.
std::vector<std::pair<Vec2, Vec2>> plan_segments(const Plan& plan, const MachineProfile& m,
                                                 const PaperProfile& paper) {
  std::vector<std::pair<Vec2, Vec2>> out;
  const PenPath* prev = nullptr;
  for (const PenPath& p : plan.paths) {
    if (p.joined && prev)
      out.push_back({to_machine(prev->points.back(), m, paper), to_machine(p.points[0], m, paper)});
    for (std::size_t i = 0; i + 1 < p.points.size(); ++i)
      out.push_back({to_machine(p.points[i], m, paper), to_machine(p.points[i + 1], m, paper)});
    prev = &p;
  }
  return out;
}

void expect_marks_contiguous(const std::vector<OutputLine>& lines) {
  std::set<int> closed;
  int current = -1;
  for (const OutputLine& l : lines) {
    if (l.mark == current) continue;
    if (current != -1) closed.insert(current);
    if (l.mark != -1) {
      EXPECT_FALSE(closed.count(l.mark)) << "mark " << l.mark << " resumes at " << l.text;
    }
    current = l.mark;
  }
}

TEST(Gcode, ParsesBackToThePlanWithShortCompactLines) {
  for (const char* keys : {"", "pen_lift = \"z-axis\"\nrapid_travel = true\n", "decimals = 6\n",
                           "origin = \"bottom-left\"\nflip_x = true\noffset_x = -20\n"}) {
    MachineProfile m = test::profile(keys);
    if (m.flip_x) m.offset_x = 0;
    const Plan plan =
        plan_marks(test::hatching_marks(12, 10, 10, 10, 190, 277, true), m, PlanOptions{});
    const auto lines = write_gcode(plan, m);
    for (const OutputLine& l : lines) EXPECT_LE(l.text.size(), 80u) << l.text;
    EXPECT_EQ(lines[1].text, "G21");
    EXPECT_EQ(lines[2].text, "G90");
    const test::ReadProgram r = test::read_gcode(texts(lines), m);
    EXPECT_EQ(r.redundant_words, 0u) << keys;
    EXPECT_FALSE(r.pen_down_at_end);
    EXPECT_NEAR(r.final_position.x, 0, 1e-12);  // returned to the origin
    EXPECT_NEAR(r.final_position.y, 0, 1e-12);
    EXPECT_EQ(r.pen_downs, plan.stats.pen_lifts);
    EXPECT_EQ(r.pen_changes, 1u);  // two pens
    const auto expected = plan_segments(plan, m, m.paper("A4"));
    const double q = std::pow(10.0, -m.decimals);
    // Same segments in the same order, up to rounding (zero-length ones vanish on output).
    std::size_t k = 0;
    for (const auto& [a, b] : expected) {
      if (distance(a, b) < q) continue;
      ASSERT_LT(k, r.segments.size());
      EXPECT_NEAR(r.segments[k].b.x, b.x, q) << keys;
      EXPECT_NEAR(r.segments[k].b.y, b.y, q) << keys;
      // Drawing lines name the mark they draw.
      EXPECT_NE(lines[std::size_t(r.segments[k].line)].mark, -1);
      ++k;
    }
    EXPECT_EQ(k, r.segments.size());
    for (const std::string& pen_line : r.pen_command_lines)
      EXPECT_EQ(pen_line.find_first_of("XY"), std::string::npos) << pen_line;
    expect_marks_contiguous(lines);
  }
}

TEST(Gcode, ServoAndDwellCommandsComeFromTheProfile) {
  const MachineProfile m = test::profile("servo_up = 30\nservo_down = 90\npen_up_delay = 0.25\n");
  const Plan plan =
      plan_marks(test::hatching_marks(2, 2, 10, 10, 100, 100, false), m, PlanOptions{});
  const auto t = texts(write_gcode(plan, m));
  EXPECT_NE(std::find(t.begin(), t.end(), "M3 S30"), t.end());
  EXPECT_NE(std::find(t.begin(), t.end(), "M3 S90"), t.end());
  EXPECT_NE(std::find(t.begin(), t.end(), "G4 P0.25"), t.end());
  const MachineProfile m5 = test::profile("");
  const auto t5 = texts(write_gcode(plan, m5));
  EXPECT_NE(std::find(t5.begin(), t5.end(), "M5"), t5.end());
}

TEST(Gcode, RefusesAPlotBeyondPaperOrTravelSayingByHowMuch) {
  Mark wide;
  wide.points = {{100, 50, 0.3}, {250, 50, 0.3}};
  const MachineProfile m = test::profile("");
  const Plan plan = plan_marks({wide}, m, PlanOptions{});
  try {
    write_gcode(plan, m);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("by 40 mm along x"), std::string::npos) << e.what();
  }
  const MachineProfile small = test::profile("travel_x = 200\n");
  Mark fits;
  fits.points = {{100, 50, 0.3}, {205.5, 50, 0.3}};
  try {
    write_gcode(plan_marks({fits}, small, PlanOptions{}), small);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("by 5.5 mm along X"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_hpgl(plan, m), InputError);  // a GRBL profile
}

TEST(Hpgl, StaysInTheDeviceWindowAndParsesBack) {
  const MachineProfile hp = load_machine_profile("hp7475a");
  for (const char* paper_name : {"A4", "A4-landscape", "A3"}) {
    const PaperProfile& paper = hp.paper(paper_name);
    // Fill the plottable part of the paper (the window is smaller than the sheet).
    const double wx = double(paper.hpgl_x_max - paper.hpgl_x_min),
                 wy = double(paper.hpgl_y_max - paper.hpgl_y_min);
    const double mx = paper.width / 2 - (paper.hpgl_rotate ? wy : wx) / 80.0 + 0.5;
    const double my = paper.height / 2 - (paper.hpgl_rotate ? wx : wy) / 80.0 + 0.5;
    const auto marks =
        test::hatching_marks(8, 8, mx, my, paper.width - 2 * mx - 10, paper.height - 2 * my, true);
    const Plan plan = test::plan_on(marks, hp, paper_name);
    const auto lines = write_hpgl(plan, hp);
    EXPECT_EQ(lines.front().text, "IN;");
    EXPECT_EQ(lines.back().text, "PU;SP0;");
    for (const OutputLine& l : lines) EXPECT_LE(l.text.size(), 80u);
    const test::ReadProgram r = test::read_hpgl(texts(lines));
    ASSERT_FALSE(r.segments.empty());
    double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
    for (const auto& s : r.segments)
      for (Vec2 v : {s.a, s.b}) {
        EXPECT_GE(v.x, paper.hpgl_x_min);
        EXPECT_LE(v.x, paper.hpgl_x_max);
        EXPECT_GE(v.y, paper.hpgl_y_min);
        EXPECT_LE(v.y, paper.hpgl_y_max);
        lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x);
        lo_y = std::min(lo_y, v.y), hi_y = std::max(hi_y, v.y);
      }
    EXPECT_GT(hi_x - lo_x, 0.8 * wx) << paper_name;
    EXPECT_GT(hi_y - lo_y, 0.8 * wy) << paper_name;
    EXPECT_EQ(r.pen_changes, 3u);  // SP1, SP2, SP0
    EXPECT_EQ(r.pen_downs, plan.stats.pen_lifts);
    expect_marks_contiguous(lines);
  }
  // Beyond the hard clip: refused with the overshoot.
  Mark edge;
  edge.points = {{1, 150, 0.3}, {100, 150, 0.3}};
  try {
    write_hpgl(test::plan_on({edge}, hp, "A4-landscape"), hp);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("along device X"), std::string::npos) << e.what();
  }
}

TEST(MachineMap, RoundTripsEveryOriginFlipAndRotation) {
  for (const char* origin : {"top-left", "bottom-left", "top-right", "bottom-right"})
    for (const char* flips : {"", "flip_x = true\n", "flip_y = true\noffset_y = 12\n"}) {
      const MachineProfile m = test::profile(std::string("origin = \"") + origin + "\"\n" + flips);
      const PaperProfile& paper = m.paper("A4");
      for (Vec2 v : {Vec2{0, 0}, Vec2{210, 297}, Vec2{12.5, 200}}) {
        const Vec2 back = to_scene(to_machine(v, m, paper), m, paper);
        EXPECT_NEAR(back.x, v.x, 1e-9);
        EXPECT_NEAR(back.y, v.y, 1e-9);
      }
    }
  const MachineProfile top = test::profile("origin = \"bottom-left\"\n");
  const Vec2 p = to_machine({10, 20}, top, top.paper("A4"));
  EXPECT_DOUBLE_EQ(p.x, 10);
  EXPECT_DOUBLE_EQ(p.y, 277);
  const MachineProfile hp = load_machine_profile("hp7475a");
  for (const char* paper : {"A4", "A3-landscape"})
    for (Vec2 v : {Vec2{30, 40}, Vec2{100, 200}}) {
      const Vec2 back = to_scene(to_machine(v, hp, hp.paper(paper)), hp, hp.paper(paper));
      EXPECT_NEAR(back.x, v.x, 1e-9);
      EXPECT_NEAR(back.y, v.y, 1e-9);
    }
  // Portrait A4 on the landscape 7475A: scene y runs along device X, scene x along device Y.
  const Vec2 a = to_machine({0, 0}, hp, hp.paper("A4")),
             b = to_machine({0, 10}, hp, hp.paper("A4"));
  EXPECT_NEAR(b.x - a.x, 400, 1e-9);
  EXPECT_NEAR(b.y - a.y, 0, 1e-9);
}

TEST(Svg, OneInkscapeLayerPerPenWithNibWidthStrokes) {
  const MachineProfile m = test::profile("");
  const Plan plan =
      plan_marks(test::hatching_marks(4, 4, 10, 10, 100, 100, true), m, PlanOptions{});
  std::ostringstream out;
  write_plan_svg(plan, m, out);
  const std::string svg = out.str();
  auto count = [&](const std::string& s) {
    std::size_t n = 0;
    for (auto at = svg.find(s); at != std::string::npos; at = svg.find(s, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("inkscape:groupmode=\"layer\""), 2u);
  EXPECT_EQ(count("inkscape:label=\"pen 1\" id=\"layer1\""), 1u);
  EXPECT_EQ(count("inkscape:label=\"pen 2\" id=\"layer2\""), 1u);
  EXPECT_EQ(count("stroke-width=\"0.3\""), 1u);
  EXPECT_EQ(count("stroke-width=\"0.5\""), 1u);
  EXPECT_EQ(count("<path "), plan.paths.size());
  EXPECT_NE(svg.find("width=\"210mm\" height=\"297mm\" viewBox=\"0 0 210 297\""),
            std::string::npos);
}

TEST(Numbers, CompactFixedDecimals) {
  EXPECT_EQ(format_fixed(10.5, 3), "10.5");
  EXPECT_EQ(format_fixed(3.0, 3), "3");
  EXPECT_EQ(format_fixed(-0.0001, 3), "0");
  EXPECT_EQ(format_fixed(1.23456, 3), "1.235");
  EXPECT_EQ(format_fixed(120, 0), "120");
  EXPECT_EQ(format_fixed(-2.50, 2), "-2.5");
}

}  // namespace
}  // namespace burin::gcode
