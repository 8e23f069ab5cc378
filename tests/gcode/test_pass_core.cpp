// pass_core (burin/gcode/pass_core.hpp): the pass maths the firmware compiles too. Its buffers
// are sized from the mark (a pass over n spine points gives at most 2 (n - 1) points in at most
// n - 1 stretches); the firmware relies on that bound, so random marks must never exceed it,
// and a buffer below it must be reported, never overrun.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "burin/gcode/pass_core.hpp"
#include "burin/gcode/passes.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

// A random wiggly mark whose width crosses the passes' drop-out thresholds often.
Mark random_mark(std::mt19937& rng, int points) {
  std::uniform_real_distribution<double> turn(-1.2, 1.2), width(0, 2.5), step(0.05, 1.5);
  Mark m;
  Vec2 at{0, 0};
  double heading = 0;
  for (int i = 0; i < points; ++i) {
    m.points.push_back({at.x, at.y, rng() % 5 == 0 ? 0.0 : width(rng)});
    heading += turn(rng);
    at = at + Vec2{std::cos(heading), std::sin(heading)} * step(rng);
  }
  return m;
}

struct Buffers {
  std::vector<Vec2> p, q, dir, points;
  std::vector<double> w, s, offsets, f, seg, arc;
  std::vector<pass_core::Piece> pieces;
  explicit Buffers(std::size_t n)
      : p(n),
        q(n),
        dir(n),
        points(2 * n),
        w(n),
        s(n),
        offsets(n),
        f(n),
        seg(n),
        arc(n),
        pieces(n) {}
  pass_core::PassScratch scratch() {
    return {offsets.data(), f.data(), q.data(), {dir.data(), seg.data(), arc.data()}};
  }
};

// The firmware's spine: pass_core::clean_spine into b; returns its point count, w_max its
// largest width.
std::size_t firmware_spine(const Mark& mark, Buffers& b, double& w_max) {
  const std::size_t m = pass_core::clean_spine(mark.points.data(), mark.points.size(), b.p.data(),
                                               b.w.data(), b.s.data());
  w_max = 0;
  for (std::size_t i = 0; i < m; ++i) w_max = std::max(w_max, b.w[i]);
  return m;
}

// The most points and stretches any pass of the mark gives, with the given buffer capacities;
// overflow set when a pass did not fit.
void run_passes(const Mark& mark, double nib, std::size_t point_cap, std::size_t piece_cap,
                std::size_t& most_points, std::size_t& most_pieces, bool& overflow) {
  Buffers b(mark.points.size());
  double w_max = 0;
  const std::size_t m = firmware_spine(mark, b, w_max);
  const int passes = pass_core::pass_count(w_max, nib, 0);
  pass_core::PassPieces pp{b.points.data(), point_cap, b.pieces.data(), piece_cap};
  most_points = most_pieces = 0;
  overflow = false;
  for (int k = 0; k < passes; ++k) {
    pp.clear();
    pass_core::clip_pass(
        b.p.data(), b.w.data(), b.s.data(), m, pass_core::pass_place(k, passes, w_max, nib, false),
        nib, b.scratch(), [&](Vec2 v, double s, double o) { pp.add(v, s, o); },
        [&] { pp.close(); });
    most_points = std::max(most_points, pp.point_count);
    most_pieces = std::max(most_pieces, pp.piece_count);
    overflow = overflow || pp.overflow;
  }
}

TEST(PassCore, RandomMarksStayWithinTheFirmwareBufferBound) {
  std::mt19937 rng(14);
  std::size_t worst_points = 0, worst_pieces = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + int(rng() % 80);
    const Mark mark = random_mark(rng, n);
    std::size_t points = 0, pieces = 0;
    bool overflow = false;
    run_passes(mark, 0.3, 2 * (n - 1), n - 1, points, pieces, overflow);
    EXPECT_FALSE(overflow) << trial;
    EXPECT_LE(points, std::size_t(2 * (n - 1))) << trial;
    EXPECT_LE(pieces, std::size_t(n - 1)) << trial;
    worst_points = std::max(worst_points, points);
    worst_pieces = std::max(worst_pieces, pieces);
  }
  // The marks do break passes into several stretches (the test exercises the drop-out rule).
  EXPECT_GE(worst_pieces, 3u);
}

TEST(PassCore, ABufferBelowThePassIsReportedNotOverrun) {
  std::mt19937 rng(7);
  const Mark mark = random_mark(rng, 60);
  std::size_t points = 0, pieces = 0;
  bool overflow = false;
  run_passes(mark, 0.3, 2 * 59, 59, points, pieces, overflow);
  ASSERT_FALSE(overflow);
  ASSERT_GT(points, 4u);
  std::size_t p2 = 0, k2 = 0;
  run_passes(mark, 0.3, points - 1, 59, p2, k2, overflow);
  EXPECT_TRUE(overflow);
  EXPECT_LE(p2, points - 1);
  if (pieces > 1) {
    run_passes(mark, 0.3, 2 * 59, pieces - 1, p2, k2, overflow);
    EXPECT_TRUE(overflow);
    EXPECT_LE(k2, pieces - 1);
  }
}

// The firmware's way (pass_core's spine and chain_passes) gives the paths mark_passes() returns
// (the host planner's).
TEST(PassCore, ChainingThroughASinkGivesMarkPasses) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Mark mark = random_mark(rng, 3 + int(rng() % 40));
    const std::vector<Polyline> expected = mark_passes(mark, 0.3, 0);
    Buffers b(mark.points.size());
    double w_max = 0;
    const std::size_t m = firmware_spine(mark, b, w_max);
    if (m < 2 || !(w_max > 0)) continue;
    std::vector<Polyline> got;
    struct Sink {
      std::vector<Polyline>& out;
      void begin() { out.emplace_back(); }
      void point(Vec2 v) { out.back().push_back(v); }
      void end() {}
    } sink{got};
    pass_core::PassPieces pp{b.points.data(), b.points.size(), b.pieces.data(), b.pieces.size()};
    const pass_core::SpineView view{b.p.data(), b.w.data(), b.s.data(), m};
    ASSERT_TRUE(pass_core::chain_passes(view, w_max, 0.3, 0, b.scratch(), pp, sink)) << trial;
    EXPECT_EQ(got, expected) << trial;
  }
}

}  // namespace
}  // namespace burin::gcode
