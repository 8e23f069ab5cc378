// The EBB streamer over a pty against the EBB emulator: a whole job at real speed (0 FIFO
// underruns, QS = the plan), and each fault (PRG button, lost byte, power loss, unplug) ends
// with the pen up and a message naming it; --resume's preamble then finishes the job so that
// the pen-down length drawn over both sessions is the plan's (no mark lost or drawn twice).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <random>

#include "burin/gcode/ebb_plan.hpp"
#include "burin/plotter/ebb_streamer.hpp"
#include "burin/sim/ebb_device.hpp"
#include "burin/sim/emulator.hpp"

namespace {

using namespace burin;
using namespace burin::core;  // scenes, marks, fields and the engine
using namespace burin::gcode;
namespace ge = burin::gcode::ebb;
namespace bp = burin::plotter;

struct Job {
  ge::EbbLimits limits;
  ge::EbbPlan plan;
  ge::EbbJob job;
  double pen_down_mm = 0;  // planned ink
  long long start[2] = {0, 0};
};

Job make_job(int strokes) {
  Job j;
  j.limits.pen_up_ms = j.limits.pen_down_ms = 60;  // the servo below slews 4000 units in 14 ms
  std::vector<ge::PlanPath> paths;
  for (int i = 0; i < strokes; ++i) {
    const double y = 20 + 1.5 * i, len = 5 + (i * 13 % 25);
    paths.push_back({{{30, y}, {30 + len, y}, {30 + len, y + 1}}, true, i});
    j.pen_down_mm += len + 1;
  }
  j.plan = ge::plan_ebb_motion(paths, j.limits, ge::MoveSyntax::lm, j.start);
  j.job = ge::ebb_job(j.plan, {"EM,1,1", "SC,4,16000", "SC,5,12000", "SC,11,4000", "SC,12,4000"},
                      ge::MoveSyntax::lm, j.start);
  return j;
}

std::vector<burin::machine::OutputLine> stream_lines(const Job& j) {
  std::vector<burin::machine::OutputLine> out;
  for (const std::string& l : j.job.lines) out.push_back({l, -1});
  return out;
}

double pen_down_length(const std::vector<sim::ExecutedMove>& moves) {
  double mm = 0;
  for (const auto& m : moves)
    if (m.pen_down) mm += std::hypot(m.to.x - m.from.x, m.to.y - m.from.y);
  return mm;
}

struct Session {
  bp::StreamReport report;
  bp::EbbBoardState board;
  std::vector<sim::ExecutedMove> drawn;
  bool pen_up_at_end = false;
  long underruns = 0;
};

// One session on a board whose position is `at` (the board of the last session, replugged).
Session run(const Job& j, sim::EbbDeviceConfig cfg, sim::Faults faults, bp::EbbOptions opt,
            const long long at[2]) {
  auto dev = std::make_unique<sim::EbbDevice>(MachineProfile{}, faults, 1.0, cfg);
  dev->set_steps(int32_t(at[0]), int32_t(at[1]));
  sim::EbbDevice* board = dev.get();
  sim::EmulatorOptions eo;
  eo.faults = faults;
  auto emu = sim::Emulator::start(MachineProfile{}, eo, std::move(dev));
  bp::OpenResult port = bp::open_port({emu->device_path(), 115200});
  EXPECT_EQ(port.status, bp::PortStatus::ok) << port.message;
  Session s;
  opt.line_end_steps = j.job.end_steps;
  s.report = bp::stream_ebb(*port.port, stream_lines(j), opt, {}, &s.board);
  port.port->close();
  emu->wait_idle(std::chrono::milliseconds(5000));
  emu->stop();
  s.drawn = board->executed();
  s.pen_up_at_end = !board->pen_touching();
  s.underruns = board->fifo_underruns();
  s.board.steps[0] = board->steps(0);  // the board's own count, also after an unplug
  s.board.steps[1] = board->steps(1);
  return s;
}

bp::EbbOptions quick() {
  bp::EbbOptions o;
  o.stall_ms = 3000;
  o.reply_timeout_ms = 1500;
  return o;
}

// Session 2 after `first`: the resume preamble from where the board is, then the rest.
Session resume(const Job& j, const Session& s1) {
  const long long at[2] = {s1.board.steps[0], s1.board.steps[1]};
  ge::EbbResume r =
      ge::ebb_resume(j.job, s1.report.lines_certain, at, j.start, j.limits, ge::MoveSyntax::lm);
  bp::EbbOptions o = quick();
  o.first_line = r.first_line;
  o.preamble = r.lines;
  return run(j, {}, {}, o, at);
}

TEST(EbbStreamer, WholeJobOnTheEmulatorEndsOnThePlanWithoutUnderruns) {
  const Job j = make_job(16);
  const long long home[2] = {0, 0};
  Session s = run(j, {}, {}, quick(), home);
  ASSERT_EQ(s.report.status, bp::StreamStatus::ok) << s.report.message;
  EXPECT_EQ(s.board.firmware, "3.0.2");
  EXPECT_EQ(s.board.fifo_depth, 16);
  EXPECT_TRUE(s.board.steps_known);
  EXPECT_EQ(s.board.steps[0], j.plan.end_steps[0]);
  EXPECT_EQ(s.board.steps[1], j.plan.end_steps[1]);
  EXPECT_EQ(s.underruns, 0);
  EXPECT_NEAR(pen_down_length(s.drawn), j.pen_down_mm, 0.01 * j.pen_down_mm);
  EXPECT_TRUE(s.pen_up_at_end);
}

void expect_resume_completes(const Job& j, const Session& s1) {
  EXPECT_TRUE(s1.pen_up_at_end) << s1.report.message;
  EXPECT_LT(s1.report.lines_certain, j.job.lines.size());
  Session s2 = resume(j, s1);
  ASSERT_EQ(s2.report.status, bp::StreamStatus::ok) << s2.report.message;
  EXPECT_EQ(s2.board.steps[0], j.plan.end_steps[0]);
  EXPECT_EQ(s2.board.steps[1], j.plan.end_steps[1]);
  const double both = pen_down_length(s1.drawn) + pen_down_length(s2.drawn);
  // No mark lost, none drawn twice: the ink over both sessions is the plan's (1 %: the pen's
  // touch-down along a move is counted whole).
  EXPECT_NEAR(both, j.pen_down_mm, 0.01 * j.pen_down_mm)
      << "session 1 " << pen_down_length(s1.drawn) << " mm, session 2 " << pen_down_length(s2.drawn)
      << " mm; resumed at line " << s1.report.lines_certain << " (" << s1.report.message << ")";
}

// Session 1 with a fault: it must end as `status` with `word` in its message; then resume.
void fault_then_resume(sim::EbbDeviceConfig cfg, sim::Faults faults, bp::StreamStatus status,
                       const std::string& word) {
  const Job j = make_job(16);
  const long long home[2] = {0, 0};
  Session s1 = run(j, cfg, faults, quick(), home);
  ASSERT_EQ(s1.report.status, status) << s1.report.message;
  EXPECT_NE(s1.report.message.find(word), std::string::npos) << s1.report.message;
  expect_resume_completes(j, s1);
}

TEST(EbbStreamer, PrgButtonPausesWithThePenUpAndResumeCompletes) {
  sim::EbbDeviceConfig cfg;
  cfg.button_at = 1.2;
  fault_then_resume(cfg, {}, bp::StreamStatus::paused, "PRG button");
}

TEST(EbbStreamer, LostByteIsCaughtByTheChecksumAndResumeCompletes) {
  sim::Faults f;
  f.lose_byte_at = 2000;
  fault_then_resume({}, f, bp::StreamStatus::device_error, "Checksum");
}

TEST(EbbStreamer, PowerLossStopsWithAMessageAndResumeCompletes) {
  sim::EbbDeviceConfig cfg;
  cfg.power_loss_at = 1.2;
  fault_then_resume(cfg, {}, bp::StreamStatus::power_lost, "power");
}

TEST(EbbStreamer, UnplugEndsTheSessionAndResumeCompletesFromTheBoardsPosition) {
  const Job j = make_job(16);
  sim::Faults f;
  f.drop_after = 60;
  const long long home[2] = {0, 0};
  Session s1 = run(j, {}, f, quick(), home);
  ASSERT_EQ(s1.report.status, bp::StreamStatus::disconnected) << s1.report.message;
  // The board runs what it had taken, then stands still, self-powered; replugged, its QS
  // says which line it finished.
  Session s1b = s1;
  for (std::size_t k = s1.report.lines_certain; k < j.job.lines.size(); ++k)
    if (j.job.end_steps[k][0] == s1.board.steps[0] && j.job.end_steps[k][1] == s1.board.steps[1])
      s1b.report.lines_certain = k + 1;
  expect_resume_completes(j, s1b);
}

}  // namespace
