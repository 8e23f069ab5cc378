// Pen-up travel against a baseline burin did not compute (docs/planning.md, "Ordering"): the
// written G-code is read back with the test's own reader, and a plain greedy nearest neighbour with
// reversal is run here, by brute force, on the same pen-down runs. burin's pen-up travel must never
// exceed it; the ink (the multiset of drawn segments) must not change with the order; a mark's
// paths stay together.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "burin/core/hatch.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/gcode/writers.hpp"
#include "plan_fixtures.hpp"
#include "program_reader.hpp"
#include "random_paths.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

// Greedy nearest neighbour with reversal from the machine origin over whole strokes, back to
// the origin at the end: O(n^2), independent of burin's grid.
double greedy_pen_up(const std::vector<std::vector<Vec2>>& strokes) {
  std::vector<bool> used(strokes.size(), false);
  Vec2 at{0, 0};
  double mm = 0;
  for (std::size_t n = 0; n < strokes.size(); ++n) {
    double best = 1e300;
    std::size_t pick = 0;
    bool reversed = false;
    for (std::size_t i = 0; i < strokes.size(); ++i) {
      if (used[i]) continue;
      const double f = distance(at, strokes[i].front()), b = distance(at, strokes[i].back());
      if (f < best) best = f, pick = i, reversed = false;
      if (b < best) best = b, pick = i, reversed = true;
    }
    used[pick] = true;
    mm += best;
    at = reversed ? strokes[pick].front() : strokes[pick].back();
  }
  return mm + distance(at, {0, 0});
}

struct Measured {
  std::size_t pen_paths = 0;  // pen-down runs in the G-code
  double burin_mm = 0, greedy_mm = 0;
};

Measured measure(const Plan& plan, const MachineProfile& machine) {
  std::vector<std::string> lines;
  for (const OutputLine& l : write_gcode(plan, machine)) lines.push_back(l.text);
  const test::ReadProgram r = test::read_gcode(lines, machine);
  return {r.strokes.size(), r.pen_up_mm, greedy_pen_up(r.strokes)};
}

std::vector<Mark> scene_marks(const std::string& path) {
  return hatch_scene(load_scene(path), HatchOptions{});
}

// Segments of every pen path (connectors between paths excluded), direction-free, 1 nm grid.
std::map<std::array<long long, 4>, int> ink(const Plan& plan) {
  std::map<std::array<long long, 4>, int> out;
  for (const PenPath& p : plan.paths)
    for (std::size_t i = 0; i + 1 < p.points.size(); ++i) {
      std::array<long long, 4> s{
          std::llround(p.points[i].x * 1e6), std::llround(p.points[i].y * 1e6),
          std::llround(p.points[i + 1].x * 1e6), std::llround(p.points[i + 1].y * 1e6)};
      if (std::make_pair(s[2], s[3]) < std::make_pair(s[0], s[1])) s = {s[2], s[3], s[0], s[1]};
      ++out[s];
    }
  return out;
}

void expect_marks_consecutive(const Plan& plan) {
  std::set<int> done;
  for (std::size_t i = 0; i < plan.paths.size(); ++i) {
    const int m = plan.paths[i].mark;
    if (i > 0 && plan.paths[i - 1].mark == m) continue;
    EXPECT_TRUE(done.insert(m).second) << "mark " << m << " drawn in two places";
  }
}

// One scene of the table: burin's pen-up <= the independent greedy figure (times
// `target`), ink the same as in the engine's order, passes together.
Measured check_scene(const std::string& name, const std::vector<Mark>& marks, int passes,
                     const std::string& paper, double target) {
  const MachineProfile machine = load_machine_profile("grbl-z-axis");
  PlanOptions options, unordered;
  options.passes = unordered.passes = passes;
  unordered.order = false;
  const Plan plan = test::plan_on(marks, machine, paper, options);
  const Plan plain = test::plan_on(marks, machine, paper, unordered);
  const Measured m = measure(plan, machine);
  std::printf("[travel] %-34s pen paths %5zu  burin %9.1f mm  greedy %9.1f mm  ratio %.3f\n",
              name.c_str(), m.pen_paths, m.burin_mm, m.greedy_mm, m.burin_mm / m.greedy_mm);
  EXPECT_LE(m.burin_mm, target * m.greedy_mm + 1e-6) << name;
  // The plan's own figure agrees with the G-code read back (0.01 mm rounding per move).
  EXPECT_NEAR(plan.stats.pen_up_mm, m.burin_mm, 1e-3 * double(m.pen_paths) + 0.01) << name;
  EXPECT_LE(plan.stats.pen_up_mm, plan.stats.greedy_pen_up_mm + 1e-6) << name;
  EXPECT_EQ(ink(plan), ink(plain)) << name << ": the order changed what is drawn";
  expect_marks_consecutive(plan);
  return m;
}

// The table: scene, passes (0 = auto), paper, bound as a multiple of greedy. The A3
// sheet of eight shapes carries the target of at most 0.85x greedy.
struct TableRow {
  const char* name;
  const char* scene;  // below BURIN_SOURCE_DIR
  int passes;
  const char* paper;
  double target;
  std::size_t min_marks;
};
constexpr TableRow kTable[] = {
    {"vortex, width 0.5, auto passes", "/tests/data/scenes/planning-vortex.json", 0, "A4", 1.0, 10},
    {"vortex, --passes 1", "/tests/data/scenes/planning-vortex.json", 1, "A4", 1.0, 10},
    {"nested masks, parallel field", "/tests/data/scenes/planning-nested.json", 0, "A4", 1.0, 50},
    {"illustration-a3 (eight shapes)", "/configs/scenes/illustration-a3.json", 0, "A3", 0.85, 300},
};

class TravelTable : public ::testing::TestWithParam<TableRow> {};

TEST_P(TravelTable, AtMostGreedyOnTheWrittenGcode) {
  const TableRow& row = GetParam();
  const auto marks = scene_marks(std::string(BURIN_SOURCE_DIR) + row.scene);
  ASSERT_GT(marks.size(), row.min_marks);
  check_scene(row.name, marks, row.passes, row.paper, row.target);
}
INSTANTIATE_TEST_SUITE_P(Scenes, TravelTable, ::testing::ValuesIn(kTable));

// Exact concentric circles (closed marks) with random starting angles, two passes each: entering
// each loop where the pen is makes the travel about one ring gap per ring.
TEST(Travel, ConcentricLoopsAreEnteredWhereThePenIs) {
  test::Lcg rng(5);
  std::vector<Mark> marks;
  const Vec2 c{80, 80};
  const int rings = 20;
  const double gap = 2.0;
  for (int k = 1; k <= rings; ++k) {
    Mark m;
    const double r = k * gap, phase = rng.uniform() * 6.283185307179586;
    for (int i = 0; i <= 180; ++i) {
      const double a = phase + 6.283185307179586 * i / 180;
      m.points.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a), 0.5});
    }
    m.points.back().x = m.points.front().x, m.points.back().y = m.points.front().y;
    marks.push_back(std::move(m));
  }
  const Measured m = check_scene("concentric loops (synthetic)", marks, 0, "A4", 1.0);
  // Home -> outer ring -> rings inward (a gap each) -> home; generous slack for the passes.
  const double bound = 2 * (distance({0, 0}, c) + rings * gap) + rings * 0.5;
  EXPECT_LE(m.burin_mm, bound);
  EXPECT_EQ(m.pen_paths, std::size_t(rings)) << "the two passes of a ring join pen-down";
}

// A closed mark whose outer pass is broken (a thin stretch) is still a loop (its centre pass is
// a whole ring), and every pass is drawn once.
TEST(Travel, AClosedMarkWithABrokenPassIsDrawnOnce) {
  Mark m;
  const double r = 10, circumference = 2 * 3.141592653589793 * r;
  for (int i = 0; i <= 180; ++i) {
    const double a = 6.283185307179586 * i / 180;
    m.points.push_back({50 + r * std::cos(a), 50 + r * std::sin(a), i > 80 && i < 90 ? 0.1 : 0.52});
  }
  m.points.back().x = m.points.front().x, m.points.back().y = m.points.front().y;
  const Plan plan = plan_marks({m}, load_machine_profile("grbl-z-axis"), PlanOptions{});
  EXPECT_GT(plan.stats.pen_down_mm, 1.8 * circumference);  // centre pass + most of the outer
  EXPECT_LT(plan.stats.pen_down_mm, 2.1 * circumference) << "a pass drawn twice";
}

// A closed ring whose outer pass the width leaves out along a stretch (0.52 mm, 0.3 mm there:
// two passes of the 0.4 mm nib, the outer one broken) is entered at its point nearest the pen,
// wherever its seed is: the pen goes down within a pass spacing of the ring's nearest point to
// the machine origin (from where the program starts), for seeds all round the ring. Entered at
// the seed instead, the pen would go down up to a diameter (20 mm) further away.
TEST(Travel, AClosedRingWithABrokenPassIsEnteredNearestThePen) {
  const MachineProfile machine = load_machine_profile("grbl-z-axis");
  for (int quarter = 0; quarter < 4; ++quarter) {
    Mark m;
    const double seed = 1.5707963267948966 * quarter;
    for (int i = 0; i <= 180; ++i) {
      const double a = seed + 6.283185307179586 * i / 180;
      m.points.push_back(
          {60 + 10 * std::cos(a), 60 + 10 * std::sin(a), i > 100 && i < 110 ? 0.3 : 0.52});
    }
    m.points.back().x = m.points.front().x, m.points.back().y = m.points.front().y;
    std::vector<std::string> lines;
    for (const OutputLine& l : write_gcode(test::plan_on({m}, machine, "A4"), machine))
      lines.push_back(l.text);
    const test::ReadProgram r = test::read_gcode(lines, machine);
    ASSERT_FALSE(r.strokes.empty());
    double nearest = 1e300;
    for (const auto& stroke : r.strokes)
      for (Vec2 p : stroke) nearest = std::min(nearest, distance(p, {0, 0}));
    EXPECT_LE(distance(r.strokes.front().front(), {0, 0}), nearest + 0.15)
        << "seed at " << 90 * quarter << " degrees: the ring was not entered nearest the pen";
    EXPECT_LE(r.strokes.size(), 2u) << "the outer pass hops the thin stretch pen-down";
  }
}

// Two passes (0.52 mm mark, 0.4 mm nib) with a narrow waist in the middle: the outer pass
// breaks there into two pieces, and the pen cannot stay down across the waist. The outer pass
// is still walked back from where the centre pass ended, piece by piece: the only lift inside
// the mark hops over the waist (about 6 mm), never back over the mark, and nothing is drawn
// twice.
TEST(Travel, ABrokenPassIsWalkedBackPieceByPiece) {
  Mark m;
  for (int i = 0; i <= 120; ++i) {
    const double x = 20 + 0.5 * i;  // 60 mm long
    const double w = std::abs(x - 50) < 3 ? 0.1 : 0.52;
    m.points.push_back({x, 50, w});
  }
  const MachineProfile machine = load_machine_profile("grbl-z-axis");
  const Plan plan = plan_marks({m}, machine, PlanOptions{});
  ASSERT_GT(plan.paths.size(), 1u) << "the waist should force a lift";
  for (std::size_t i = 1; i < plan.paths.size(); ++i) {
    const double hop = distance(plan.paths[i - 1].points.back(), plan.paths[i].points.front());
    EXPECT_LT(hop, 10.0) << "hop " << i << " crosses back over the 60 mm mark";
  }
  // Centre pass 60 mm + outer pieces 2 x ~27 mm + a join at the end: well under a second
  // crossing of the mark.
  EXPECT_LT(plan.stats.pen_down_mm, 2 * 60.0 + 1) << "the pen went back over the mark";
}

}  // namespace
}  // namespace burin::gcode
