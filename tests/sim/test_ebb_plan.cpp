// The host EBB planner (gcode/ebb_plan) run through the board's own step maths (sim/ebb_isr):
// every plan ends exactly on its last vertex's step position, moves never run past their
// planned time, and single lines take the closed-form trapezoid/triangle time.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "burin/gcode/ebb_plan.hpp"
#include "burin/sim/ebb_device.hpp"
#include "burin/sim/ebb_isr.hpp"

namespace {

using namespace burin;
using namespace burin::core;  // scenes, marks, fields and the engine
using namespace burin::gcode;
using namespace burin::gcode::ebb;

struct Replay {
  long long steps[2] = {0, 0};
  uint64_t ticks = 0;
  uint64_t late_moves = 0;  // moves that ran longer than planned
  uint64_t reversals = 0;   // moves in which axis 1 stepped against its Steps sign
};

Replay replay(const EbbPlan& plan, MoveSyntax syntax) {
  sim::ebb::Isr isr;
  Replay r;
  for (const EbbMove& m : plan.moves) {
    if (m.kind == EbbMove::Kind::pen) {
      r.ticks += uint64_t(m.duration_ms) * 25;
      continue;
    }
    std::string why;
    std::optional<sim::ebb::QueuedMove> q;
    if (syntax == MoveSyntax::lm) {
      sim::ebb::LowLevelArgs a;
      for (int k = 0; k < 2; ++k)
        a.rate[k] = m.rate[k], a.steps[k] = m.steps[k], a.accel[k] = m.accel[k];
      a.clear = 3;
      q = sim::ebb::queue_low_level(a, false, true, &why);
    } else {
      q = sim::ebb::queue_simple(m.duration_ms, m.steps[0], m.steps[1], 0, true, &why);
    }
    EXPECT_TRUE(q) << move_command(m, syntax) << ": " << why;
    if (!q) continue;
    isr.load(*q);
    uint64_t used = isr.run(uint64_t(m.ticks) * 4 + 100);
    EXPECT_FALSE(isr.busy()) << "move never finished: " << move_command(m, syntax);
    r.ticks += used;
    if (used > m.ticks + (syntax == MoveSyntax::sm ? 25u : 1u)) ++r.late_moves;
    if (std::abs(isr.debug().position) != std::abs(m.steps[0])) ++r.reversals;
  }
  r.steps[0] = isr.position(0);
  r.steps[1] = isr.position(1);
  return r;
}

std::vector<PlanPath> random_paths(std::mt19937_64& rng, int n_paths) {
  std::uniform_real_distribution<double> x(0, 300), y(0, 218), step(-3, 3);
  std::uniform_int_distribution<int> len(2, 40);
  std::vector<PlanPath> paths;
  for (int p = 0; p < n_paths; ++p) {
    PlanPath path;
    path.pen_down = true;
    Vec2 at{x(rng), y(rng)};
    for (int i = len(rng); i-- > 0;) {
      path.points.push_back(at);
      at = {std::clamp(at.x + step(rng), 0.0, 300.0), std::clamp(at.y + step(rng), 0.0, 218.0)};
    }
    paths.push_back(path);
  }
  return paths;
}

TEST(EbbPlan, FinalStepPositionIsThePlansToTheStepWithLM) {
  std::mt19937_64 rng(7);
  EbbLimits lim;
  const long long start[2] = {0, 0};
  for (int run = 0; run < 20; ++run) {
    auto paths = random_paths(rng, 30);
    EbbPlan plan = plan_ebb_motion(paths, lim, MoveSyntax::lm, start);
    long long want[2];
    motor_steps(paths.back().points.back(), lim.steps_per_mm, want);
    ASSERT_EQ(plan.end_steps[0], want[0]);
    ASSERT_EQ(plan.end_steps[1], want[1]);
    Replay r = replay(plan, MoveSyntax::lm);
    EXPECT_EQ(r.steps[0], want[0]) << "run " << run;
    EXPECT_EQ(r.steps[1], want[1]) << "run " << run;
    EXPECT_EQ(r.late_moves, 0u);
    EXPECT_EQ(r.reversals, 0u);
    // Executed time (board ticks) matches the planned time within 0.5 %.
    EXPECT_NEAR(double(r.ticks) / 25000.0, plan.seconds, plan.seconds * 0.005);
  }
}

TEST(EbbPlan, SmFallbackEndsOnThePlanToo) {
  std::mt19937_64 rng(8);
  EbbLimits lim;
  const long long start[2] = {100, -40};
  auto paths = random_paths(rng, 40);
  EbbPlan plan = plan_ebb_motion(paths, lim, MoveSyntax::sm, start);
  Replay r = replay(plan, MoveSyntax::sm);
  long long want[2];
  motor_steps(paths.back().points.back(), lim.steps_per_mm, want);
  EXPECT_EQ(r.steps[0] + start[0], want[0]);
  EXPECT_EQ(r.steps[1] + start[1], want[1]);
  EXPECT_NEAR(double(r.ticks) / 25000.0, plan.seconds, plan.seconds * 0.01);
}

// A straight line from rest to rest: trapezoid L/v + v/a when it reaches v, else the triangle
// 2*sqrt(L/a). Motor speed caps do not bind along x (|ux+uy| = 1: 300 mm/s at 80 steps/mm).
TEST(EbbPlan, StraightLineTakesTheClosedFormTime) {
  EbbLimits lim;
  lim.pen_down = {100, 1000};
  lim.pen_up_ms = lim.pen_down_ms = 0;
  const long long start[2] = {0, 0};
  for (double L : {0.5, 2.0, 10.0, 50.0, 200.0}) {
    PlanPath p{{{0, 0}, {L, 0}}, true, 0};
    EbbPlan plan = plan_ebb_motion({p}, lim, MoveSyntax::lm, start);
    const double v = 100, a = 1000;
    const double want = L >= v * v / a ? L / v + v / a : 2 * std::sqrt(L / a);
    EXPECT_NEAR(plan.seconds, want, want * 0.002 + 2 / 25000.0) << "L=" << L;
  }
}

TEST(EbbPlan, CornersSlowDownAndReversalsStop) {
  EbbLimits lim;
  lim.pen_up_ms = lim.pen_down_ms = 0;
  const long long start[2] = {0, 0};
  auto time_of = [&](std::vector<Vec2> pts) {
    return plan_ebb_motion({PlanPath{pts, true, 0}}, lim, MoveSyntax::lm, start).seconds;
  };
  const double straight = time_of({{0, 0}, {50, 0}, {100, 0}});
  const double corner = time_of({{0, 0}, {50, 0}, {50, 50}});
  const double back = time_of({{0, 0}, {50, 0}, {0, 0}});
  const double two_lines = 2 * time_of({{0, 0}, {50, 0}});
  EXPECT_LT(straight, corner);
  EXPECT_LT(corner, two_lines);
  EXPECT_NEAR(back, two_lines, two_lines * 0.002);  // a reversal comes to rest
}

TEST(EbbPlan, PenChangesAndTravelAreInserted) {
  EbbLimits lim;
  const long long start[2] = {0, 0};
  std::vector<PlanPath> paths = {{{{10, 10}, {20, 10}}, true, 0}, {{{30, 30}, {40, 30}}, true, 1}};
  EbbPlan plan = plan_ebb_motion(paths, lim, MoveSyntax::lm, start);
  std::string seq;
  for (const EbbMove& m : plan.moves)
    seq += m.kind == EbbMove::Kind::pen ? (m.pen_down ? "D" : "U") : (m.pen_down ? "d" : "t");
  // travel, down, draw, up, travel, down, draw, up (runs of moves collapsed)
  std::string runs;
  for (char c : seq)
    if (runs.empty() || runs.back() != c) runs += c;
  EXPECT_EQ(runs, "tDdUtDdU");
  EXPECT_FALSE(plan.pen_down_at_end);
}

}  // namespace

namespace {

// Hatching-like strokes: many short straight lines with pen lifts between.
std::vector<burin::gcode::ebb::PlanPath> hatch(int n) {
  std::vector<burin::gcode::ebb::PlanPath> paths;
  for (int i = 0; i < n; ++i) {
    const double y = 10 + 0.4 * i, len = 2 + (i * 37 % 60);
    paths.push_back({{{20, y}, {20 + len, y + 0.1}}, true, i});
  }
  return paths;
}

// Moves shorter than the board can parse are merged: every motion move of a plan lasts at least
// min_move_s unless it ends a run that is itself shorter (pen change or a sharp corner next).
TEST(EbbPlan, MovesLastAtLeastTheMinimumWhereTheyCan) {
  EbbLimits lim;
  const long long start[2] = {0, 0};
  std::mt19937_64 rng(9);
  auto paths = random_paths(rng, 60);
  for (auto& p : hatch(100)) paths.push_back(p);
  EbbPlan plan = plan_ebb_motion(paths, lim, MoveSyntax::lm, start);
  size_t motion = 0, short_moves = 0;
  for (size_t i = 0; i < plan.moves.size(); ++i) {
    if (plan.moves[i].kind != EbbMove::Kind::motion) continue;
    ++motion;
    if (plan.moves[i].ticks < lim.min_move_s * kIsrHz) ++short_moves;
  }
  std::printf("moves %zu, shorter than %.0f ms: %zu\n", motion, lim.min_move_s * 1000, short_moves);
  EXPECT_LT(double(short_moves), 0.05 * double(motion));
}

// The planned job streamed to the board model as fast as it takes bytes (its parser blocks on
// a full FIFO): with moves of at least 4 ms the FIFO never runs dry, at the boot depth of one
// and at the streamer's depth; the board ends on the plan's step position.
TEST(EbbPlan, PlannedJobRunsOnTheBoardWithoutFifoUnderruns) {
  EbbLimits lim;
  const long long start[2] = {0, 0};
  std::mt19937_64 rng(10);
  auto paths = random_paths(rng, 15);
  for (auto& p : hatch(60)) paths.push_back(p);
  EbbPlan plan = plan_ebb_motion(paths, lim, MoveSyntax::lm, start);
  for (int depth : {1, 16}) {
    sim::EbbDevice dev(MachineProfile{}, sim::Faults{}, 1.0, {});
    std::string job = "EM,1,1\rCU,4," + std::to_string(depth) + "\r";
    for (const EbbMove& m : plan.moves) job += move_command(m, MoveSyntax::lm) + "\r";
    double t = 0;
    while (!job.empty() && t < 3600) {
      dev.advance(t);
      const size_t n = std::min<size_t>(job.size(), size_t(dev.rx_free()));
      dev.receive(job.substr(0, n), t);
      job.erase(0, n);
      t += 0.0005;  // the host writes again within half a millisecond
    }
    dev.advance(t + plan.seconds + 1);
    EXPECT_EQ(dev.fifo_underruns(), 0) << "depth " << depth;
    EXPECT_EQ(dev.steps(0), plan.end_steps[0]);
    EXPECT_EQ(dev.steps(1), plan.end_steps[1]);
    // The board's busy time is the plan's time (pen delays included) within 2 %.
    EXPECT_NEAR(dev.busy_seconds(), plan.seconds, 0.02 * plan.seconds) << "depth " << depth;
  }
}

}  // namespace
