#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "burin/gcode/plan.hpp"
#include "plan_fixtures.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

// Pen-down segments of a plan (merge connectors excluded), direction-free, rounded to 1 um.
std::multiset<std::array<long, 4>> ink(const Plan& plan) {
  std::multiset<std::array<long, 4>> out;
  auto um = [](double v) { return std::lround(v * 1000); };
  for (const PenPath& p : plan.paths)
    for (std::size_t i = 0; i + 1 < p.points.size(); ++i) {
      std::array<long, 4> s{um(p.points[i].x), um(p.points[i].y), um(p.points[i + 1].x),
                            um(p.points[i + 1].y)};
      if (std::make_pair(s[2], s[3]) < std::make_pair(s[0], s[1])) s = {s[2], s[3], s[0], s[1]};
      out.insert(s);
    }
  return out;
}

TEST(Plan, OrderingChangesNoInk) {
  const auto marks = test::hatching_marks(30, 12, 10, 10, 180, 250, true);
  const MachineProfile m = test::profile("");
  PlanOptions unordered;
  unordered.order = false;
  const Plan a = plan_marks(marks, m, unordered);
  const Plan b = plan_marks(marks, m, PlanOptions{});
  EXPECT_EQ(ink(a), ink(b));
  EXPECT_NEAR(a.stats.pen_down_mm, b.stats.pen_down_mm, 1.0);  // connectors only differ
  EXPECT_LT(b.stats.pen_up_mm, 0.6 * a.stats.pen_up_mm);
}

TEST(Plan, PensAscendAndEveryMarkStaysTogether) {
  auto marks = test::hatching_marks(10, 10, 10, 10, 180, 250, true);
  const Plan plan = plan_marks(marks, test::profile(""), PlanOptions{});
  int pen = 0;
  std::set<int> finished;
  int current = -2;
  for (const PenPath& p : plan.paths) {
    EXPECT_GE(p.pen, pen);
    pen = p.pen;
    EXPECT_EQ(p.pen, marks[std::size_t(p.mark)].pen);
    if (p.mark != current) {
      EXPECT_FALSE(finished.count(p.mark)) << "mark " << p.mark << " split apart";
      finished.insert(current);
      current = p.mark;
    }
  }
  std::set<int> all;
  for (const PenPath& p : plan.paths) all.insert(p.mark);
  EXPECT_EQ(all.size(), marks.size());
}

TEST(Plan, StatsAddUpAndImprovementBeatsGreedy) {
  const auto marks = test::hatching_marks(40, 25, 5, 5, 200, 285, false, 9);
  const MachineProfile m = test::profile("");
  PlanOptions greedy;
  greedy.improve = false;
  const Plan g = plan_marks(marks, m, greedy), b = plan_marks(marks, m, PlanOptions{});
  EXPECT_LE(b.stats.pen_up_mm, g.stats.pen_up_mm);
  double down = 0;
  std::size_t lifts = 0;
  for (const PenPath& p : b.paths) {
    lifts += p.joined ? 0 : 1;
    for (std::size_t i = 1; i < p.points.size(); ++i)
      down += distance(p.points[i - 1], p.points[i]);
  }
  EXPECT_EQ(b.stats.pen_lifts, lifts);
  EXPECT_GE(b.stats.pen_down_mm, down - 1e-9);
  EXPECT_LE(b.stats.pen_down_mm, down + double(b.paths.size()) * m.merge_tolerance);
}

TEST(Plan, SamePlanEveryTime) {
  const auto marks = test::hatching_marks(20, 20, 5, 5, 200, 285, true, 5);
  const MachineProfile m = test::profile("");
  const Plan a = plan_marks(marks, m, PlanOptions{}), b = plan_marks(marks, m, PlanOptions{});
  ASSERT_EQ(a.paths.size(), b.paths.size());
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    EXPECT_EQ(a.paths[i].mark, b.paths[i].mark);
    EXPECT_EQ(a.paths[i].points, b.paths[i].points);
  }
}

TEST(Plan, TouchingEndsAreMergedWithoutALift) {
  Mark a, b;
  a.points = {{10, 10, 0.2}, {20, 10, 0.2}};
  b.points = {{20.01, 10, 0.2}, {30, 10, 0.2}};
  const Plan plan = plan_marks({a, b}, test::profile(""), PlanOptions{});
  ASSERT_EQ(plan.paths.size(), 2u);
  EXPECT_TRUE(plan.paths[1].joined);
  EXPECT_EQ(plan.stats.pen_lifts, 1u);
}

TEST(Plan, PressureModeMapsWidthToDepth) {
  const MachineProfile m = test::profile("pen_lift = \"z-axis\"\nz_down = 0\nz_max_depth = -2\n");
  PlanOptions o;
  o.z_pressure = true;
  const Mark mark = test::tapered_mark({10, 10}, {50, 10}, 2.0, 41);
  const Plan plan = plan_marks({mark}, m, o);
  ASSERT_EQ(plan.paths.size(), 1u);  // one pass, the brush makes the width
  const PenPath& p = plan.paths[0];
  ASSERT_EQ(p.z.size(), p.points.size());
  EXPECT_NEAR(p.z.front(), 0, 1e-9);
  EXPECT_NEAR(*std::min_element(p.z.begin(), p.z.end()), -2, 1e-9);
}

TEST(Estimate, TrapezoidMatchesHandComputation) {
  // One 100 mm line: accelerate at 500 mm/s^2 to 50 mm/s (2.5 mm), cruise 95 mm, decelerate.
  const MachineProfile m = test::profile(
      "draw_feed = 3000\ntravel_feed = 6000\nacceleration = 500\npen_up_delay = 0.1\n"
      "pen_down_delay = 0.2\n");
  Plan plan;
  PenPath p;
  p.points = {{0, 0}, {100, 0}};
  plan.paths.push_back(p);
  const double draw = 2 * (50.0 / 500) + 95 / 50.0;
  // Travel 100 mm home at up to 100 mm/s: 10 mm accelerating, 80 cruising, 10 braking.
  const double back = 2 * (100.0 / 500) + 80 / 100.0;
  EXPECT_NEAR(estimate_seconds(plan, m), draw + back + 0.1 + 0.2, 1e-9);
  // Corners cost time: a zig-zag of the same length takes longer than the straight line.
  Plan zig;
  PenPath z;
  for (int i = 0; i <= 20; ++i) z.points.push_back({i * 5.0, (i % 2) * 5.0});
  zig.paths.push_back(z);
  double len = 0;
  for (std::size_t i = 1; i < z.points.size(); ++i) len += distance(z.points[i - 1], z.points[i]);
  EXPECT_GT(estimate_seconds(zig, m), len / 50.0 + 0.3);
}

}  // namespace
}  // namespace burin::gcode
