// The moves a resumed EBB session adds (docs/ebb.md, "Resume") run through the board's own
// integer maths (sim/ebb_isr.hpp): a travel back to the resume point is a constant-acceleration
// trapezoid of LM moves within the profile's pen-up limits, ending on the job's step; with a
// profile for old firmware (no LM) it is one SM move. And a two-pen job streamed to the
// emulator waits at the pen change with the board idle until it is told to continue.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "burin/gcode/ebb_plan.hpp"
#include "burin/plotter/ebb_streamer.hpp"
#include "burin/sim/ebb_device.hpp"
#include "burin/sim/ebb_isr.hpp"
#include "burin/sim/emulator.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace {

using namespace burin;
namespace ge = burin::gcode::ebb;
namespace bp = burin::plotter;

MachineProfile axidraw() {
  return load_machine_profile(std::string(BURIN_SOURCE_DIR) + "/configs/machines/axidraw-v3.toml");
}

// Strokes across the paper, far from home: the job's lines carry their meaning as a writer's
// would (read once by the EBB reader), and `pen` from stroke `second_pen` on.
struct Job {
  ge::EbbJob job;
  ge::EbbPlan plan;
  std::vector<machine::OutputLine> lines;
  double ink_mm = 0;
};
Job make_job(const MachineProfile& m, int strokes, int second_pen = -1) {
  Job j;
  ge::EbbLimits limits;
  limits.pen_up_ms = limits.pen_down_ms = 60;
  std::vector<ge::PlanPath> paths;
  for (int i = 0; i < strokes; ++i) {
    const double y = 120 + 2.0 * i, len = 20 + (i * 7 % 15);
    paths.push_back({{{150, y}, {150 + len, y}}, true, i});
    j.ink_mm += len;
  }
  const long long home[2] = {0, 0};
  j.plan = ge::plan_ebb_motion(paths, limits, ge::MoveSyntax::lm, home);
  j.job = ge::ebb_job(j.plan, {"EM,1,1", "SP,1,60"}, ge::MoveSyntax::lm, home);
  std::vector<machine::OutputLine> bare;
  for (const std::string& t : j.job.lines) bare.push_back({t, -1});
  j.lines = machine::with_meaning(bare, m);
  int pen = 1;
  for (std::size_t i = 0; i < j.lines.size(); ++i) {
    const std::size_t move = i >= 2 ? i - 2 : 0;
    if (i >= 2 && second_pen >= 0 && j.plan.moves[move].path >= second_pen) pen = 2;
    j.lines[i].meaning.pen = pen;
  }
  return j;
}

std::vector<long long> fields(const std::string& command) {
  std::vector<long long> f;
  std::stringstream s(command);
  std::string item;
  std::getline(s, item, ',');
  while (std::getline(s, item, ',')) f.push_back(std::atoll(item.c_str()));
  return f;
}

TEST(EbbResumeMoves, ATravelBackIsAnLmTrapezoidWithinThePenUpLimitsEndingOnTheStep) {
  const MachineProfile m = axidraw();
  const Job j = make_job(m, 10);
  // Resume at the 6th stroke's pen-up travel, the board standing at home (0, 0).
  std::size_t first = 0, strokes = 0;
  for (std::size_t i = 0; i < j.job.lines.size() && !first; ++i)
    if (j.job.lines[i].rfind("SP,1", 0) == 0 && ++strokes == 6) first = i + 1;
  ASSERT_GT(first, 0u);
  const long long home[2] = {0, 0};
  const bp::EbbResumeLines r = bp::ebb_resume_lines(j.lines, first, home, m);
  ASSERT_FALSE(r.lines.empty());
  EXPECT_EQ(r.lines.front().rfind("SP,1,", 0), 0u) << r.lines.front();
  EXPECT_EQ(r.first, first);
  // The board's own arithmetic: each LM queued as the firmware parses it, then its ISR.
  sim::ebb::Isr isr;
  uint64_t ticks = 0;
  double fastest_hz = 0;
  std::vector<int> accel_sign;
  for (std::size_t k = 1; k < r.lines.size(); ++k) {
    ASSERT_EQ(r.lines[k].rfind("LM,", 0), 0u) << r.lines[k];
    const std::vector<long long> f = fields(r.lines[k]);
    ASSERT_EQ(f.size(), 7u) << r.lines[k];
    sim::ebb::LowLevelArgs a;
    for (int axis = 0; axis < 2; ++axis) {
      a.rate[axis] = int32_t(f[std::size_t(3 * axis)]);
      a.steps[axis] = int32_t(f[std::size_t(3 * axis + 1)]);
      a.accel[axis] = int32_t(f[std::size_t(3 * axis + 2)]);
    }
    a.clear = uint32_t(f[6]);
    std::string why;
    const auto q = sim::ebb::queue_low_level(a, false, true, &why);
    ASSERT_TRUE(q.has_value()) << r.lines[k] << ": " << why;
    isr.load(*q);
    uint64_t t = 0;
    while (isr.busy() && t < 10'000'000) t += isr.run(100'000);
    ASSERT_FALSE(isr.busy()) << r.lines[k] << " never ends";
    ticks += t;
    const int dominant = std::llabs(f[1]) >= std::llabs(f[4]) ? 0 : 1;
    accel_sign.push_back(f[std::size_t(3 * dominant + 2)] > 0   ? 1
                         : f[std::size_t(3 * dominant + 2)] < 0 ? -1
                                                                : 0);
    for (int axis = 0; axis < 2; ++axis) {
      const double r0 = double(f[std::size_t(3 * axis)]);
      const double r1 = r0 + double(f[std::size_t(3 * axis + 2)]) * double(t);
      fastest_hz = std::max(fastest_hz, std::max(r0, r1) * sim::ebb::kIsrHz / 2147483648.0);
    }
  }
  // Accelerate, (cruise,) decelerate: the ramps of a trapezoid, not one constant rate.
  ASSERT_GE(accel_sign.size(), 2u);
  EXPECT_EQ(accel_sign.front(), 1);
  EXPECT_EQ(accel_sign.back(), -1);
  EXPECT_EQ(isr.position(0), j.job.end_steps[first - 1][0]);
  EXPECT_EQ(isr.position(1), j.job.end_steps[first - 1][1]);
  // Within the pen-up limits: no motor beyond 24,000 steps/s or the travel speed (1 % for
  // the rate raised so a motor never falls short), and the time of the ideal trapezoid.
  const double x = double(j.job.end_steps[first - 1][0] + j.job.end_steps[first - 1][1]) / 160;
  const double y = double(j.job.end_steps[first - 1][0] - j.job.end_steps[first - 1][1]) / 160;
  const double d = std::hypot(x, y), v = m.travel_feed / 60, acc = m.ebb_pen_up_acceleration;
  const double ideal = d > v * v / acc ? d / v + v / acc : 2 * std::sqrt(d / acc);
  EXPECT_LE(fastest_hz, 24000 * 1.01);
  EXPECT_LE(fastest_hz, v * m.ebb_steps_per_mm * std::sqrt(2.0) * 1.01);
  EXPECT_NEAR(double(ticks) / sim::ebb::kIsrHz, ideal, 0.05 * ideal) << d << " mm";
  std::printf(
      "resume travel %.1f mm: %zu LM moves, %.3f s (ideal trapezoid %.3f s), peak %.0f "
      "steps/s\n",
      d, accel_sign.size(), double(ticks) / sim::ebb::kIsrHz, ideal, fastest_hz);

  // Firmware without LM: the same travel is one SM move, as the job's own moves are.
  MachineProfile old = m;
  old.ebb_moves = machine::EbbMoves::sm;
  const bp::EbbResumeLines s = bp::ebb_resume_lines(j.lines, first, home, old);
  ASSERT_EQ(s.lines.size(), 2u);
  EXPECT_EQ(s.lines[1].rfind("SM,", 0), 0u) << s.lines[1];
  const std::vector<long long> f = fields(s.lines[1]);
  EXPECT_EQ(f[1], j.job.end_steps[first - 1][0]);
  EXPECT_EQ(f[2], j.job.end_steps[first - 1][1]);
}

// Two pens on the emulator over a pty: the session stops before the first line of pen 2 with
// everything before it run (the board idle), asks (on_program_pause once), waits until the
// caller continues, then finishes: all ink drawn, the board on the plan's last step.
TEST(EbbResumeMoves, APenChangeWaitsWithTheBoardIdleUntilContinued) {
  const MachineProfile m = axidraw();
  const Job j = make_job(m, 8, 4);
  auto dev = std::make_unique<sim::EbbDevice>(m, sim::Faults{}, 0.0);
  sim::EbbDevice* board = dev.get();
  sim::EmulatorOptions eo;
  eo.speed = 0;
  auto emu = sim::Emulator::start(m, eo, std::move(dev));
  bp::OpenResult port = bp::open_port({emu->device_path(), 115200});
  ASSERT_EQ(port.status, bp::PortStatus::ok) << port.message;
  using Clock = std::chrono::steady_clock;
  int asked = 0;
  bool idle_when_asked = false;
  Clock::time_point asked_at{};
  bp::StreamHooks hooks;
  hooks.on_program_pause = [&] {
    ++asked;
    asked_at = Clock::now();
    idle_when_asked = emu->wait_idle(std::chrono::milliseconds(0));
  };
  hooks.poll_control = [&] {
    const bool waited = asked > 0 && Clock::now() - asked_at > std::chrono::milliseconds(300);
    return waited ? bp::ControlRequest::resume : bp::ControlRequest::none;
  };
  bp::EbbOptions o;
  o.stall_ms = 3000;
  const auto t0 = Clock::now();
  const bp::StreamReport r = bp::stream_ebb(*port.port, j.lines, o, hooks);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  port.port->close();
  emu->wait_idle(std::chrono::milliseconds(5000));
  emu->stop();
  ASSERT_EQ(r.status, bp::StreamStatus::ok) << r.message;
  EXPECT_EQ(asked, 1);
  EXPECT_TRUE(idle_when_asked);
  EXPECT_GE(s, 0.3);
  double ink = 0;
  for (const auto& mv : board->executed())
    if (mv.pen_down) ink += std::hypot(mv.to.x - mv.from.x, mv.to.y - mv.from.y);
  EXPECT_NEAR(ink, j.ink_mm, 0.01 * j.ink_mm);
  EXPECT_EQ(board->steps(0), j.plan.end_steps[0]);
  EXPECT_EQ(board->steps(1), j.plan.end_steps[1]);
}

}  // namespace
