// The planner and writers on real engine output (configs/scenes/default.json).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "burin/core/hatch.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/gcode/passes.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/gcode/writers.hpp"
#include "program_reader.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

const std::vector<Mark>& real_marks() {
  static const std::vector<Mark> marks =
      hatch_scene(load_scene(BURIN_SOURCE_DIR "/configs/scenes/default.json"), HatchOptions{});
  return marks;
}

double outside_outline(const Mark& m, Vec2 v) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < m.points.size(); ++i) {
    const Vec2 a{m.points[i].x, m.points[i].y}, b{m.points[i + 1].x, m.points[i + 1].y};
    const Vec2 d = b - a;
    const double l2 = dot(d, d);
    const double t = l2 > 0 ? std::clamp(dot(v - a, d) / l2, 0.0, 1.0) : 0;
    const double w = m.points[i].width + (m.points[i + 1].width - m.points[i].width) * t;
    best = std::min(best, distance(v, a + d * t) - w / 2);
  }
  return best;
}

TEST(RealScene, PassesStayInsideEveryMark) {
  const auto& marks = real_marks();
  ASSERT_GT(marks.size(), 10u);
  const double nib = 0.3;
  std::size_t multi_pass = 0;
  for (const Mark& m : marks) {
    const auto paths = mark_passes(m, nib, 0);
    multi_pass += mark_pass_pieces(m, nib, 0).size() > 1 ? 1 : 0;
    for (const Polyline& p : paths)
      for (Vec2 v : p) ASSERT_LE(outside_outline(m, v), nib / 2 + 1e-6);
  }
  EXPECT_GT(multi_pass, 0u) << "the default scene has marks wider than the nib";
}

TEST(RealScene, OrderingKeepsTheInkAndShortensTravel) {
  const MachineProfile m = load_machine_profile("generic-grbl-servo");
  PlanOptions off;
  off.order = false;
  const Plan a = plan_marks(real_marks(), m, off), b = plan_marks(real_marks(), m, PlanOptions{});
  std::map<std::array<long, 4>, int> ink;
  auto add = [&](const Plan& plan, int sign) {
    for (const PenPath& p : plan.paths)
      for (std::size_t i = 0; i + 1 < p.points.size(); ++i) {
        std::array<long, 4> s{std::lround(p.points[i].x * 1e3), std::lround(p.points[i].y * 1e3),
                              std::lround(p.points[i + 1].x * 1e3),
                              std::lround(p.points[i + 1].y * 1e3)};
        if (std::make_pair(s[2], s[3]) < std::make_pair(s[0], s[1])) s = {s[2], s[3], s[0], s[1]};
        ink[s] += sign;
      }
  };
  add(a, 1);
  add(b, -1);
  for (const auto& [segment, count] : ink) EXPECT_EQ(count, 0);
  EXPECT_LT(b.stats.pen_up_mm, a.stats.pen_up_mm);
}

TEST(RealScene, GcodeAndHpglParseBack) {
  const MachineProfile grbl = load_machine_profile("grbl-z-axis");
  const Plan plan = plan_marks(real_marks(), grbl, PlanOptions{});
  std::vector<std::string> lines;
  for (const OutputLine& l : write_gcode(plan, grbl)) lines.push_back(l.text);
  const test::ReadProgram r = test::read_gcode(lines, grbl);
  EXPECT_EQ(r.redundant_words, 0u);
  EXPECT_EQ(r.pen_downs, plan.stats.pen_lifts);
  double drawn = 0;
  for (const auto& s : r.segments) drawn += distance(s.a, s.b);
  EXPECT_NEAR(drawn, plan.stats.pen_down_mm, 0.01 * plan.stats.pen_down_mm);

  const MachineProfile hp = load_machine_profile("hp7475a");
  const Plan hplan = plan_marks(real_marks(), hp, PlanOptions{});
  std::vector<std::string> hl;
  for (const OutputLine& l : write_hpgl(hplan, hp)) hl.push_back(l.text);
  const test::ReadProgram h = test::read_hpgl(hl);
  const PaperProfile& a4 = hp.paper("A4");
  for (const auto& s : h.segments)
    for (Vec2 v : {s.a, s.b}) {
      ASSERT_GE(v.x, a4.hpgl_x_min);
      ASSERT_LE(v.x, a4.hpgl_x_max);
      ASSERT_GE(v.y, a4.hpgl_y_min);
      ASSERT_LE(v.y, a4.hpgl_y_max);
    }
  double hdrawn = 0;
  for (const auto& s : h.segments) hdrawn += distance(s.a, s.b) / 40;
  EXPECT_NEAR(hdrawn, hplan.stats.pen_down_mm, 0.01 * hplan.stats.pen_down_mm);
}

}  // namespace
}  // namespace burin::gcode
