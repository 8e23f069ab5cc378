// EBB sessions through the burin executable on an EiBotBoard emulator on a pty, for what a
// session must survive besides the board's own faults (docs/ebb.md): an unplug (the journal
// names the last completed move, the pen state is the one that move left, --resume completes),
// a board reset (named, pen up, --resume from the home corner completes), the firmware's
// version choosing the move syntax (V for a streamed job, ebb_firmware for a written one),
// and pen changes between pens (a prompt, a bounded wait with the pen up).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "burin/plotter/journal.hpp"
#include "e2e_support.hpp"
#include "ebb_support.hpp"
#include "run_burin.hpp"

namespace {

using namespace burin::test::e2e;
using namespace burin::test::ebb;
using burin::test::run_burin;
using burin::test::RunResult;
using burin::test::TempDir;

const std::string kAxi = std::string(BURIN_SOURCE_DIR) + "/configs/machines/axidraw-v3.toml";

double ink_mm(const std::vector<burin::sim::LoggedMove>& v) {
  double mm = 0;
  for (const auto& x : v) mm += std::hypot(x.to.x - x.from.x, x.to.y - x.from.y);
  return mm;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A copy of the axidraw-v3 profile with `key = value` added to its [machine] table.
std::string profile_with(const TempDir& d, const std::string& key, const std::string& value) {
  std::string text = read_text(kAxi);
  const std::size_t at = text.find("[machine]");
  text.insert(text.find('\n', at) + 1, key + " = " + value + "\n");
  const std::string path = d.file("axidraw-" + key + ".toml");
  std::ofstream(path) << text;
  return path;
}

std::size_t count_lines(const std::string& path, const std::string& name) {
  std::size_t n = 0;
  for (const JobLine& l : job_lines(path)) n += l.name == name;
  return n;
}

class EbbSession : public ::testing::Test {
 protected:
  void SetUp() override { axi_ = burin::load_machine_profile(kAxi); }
  // The uninterrupted plot's pen-down moves.
  std::vector<burin::sim::LoggedMove> reference(const TempDir& d) {
    Board ref = start_board(axi_, d.file("ref.log"));
    const RunResult r = plot(*ref.emu, kAxi, d, {"--journal", d.file("ref.journal")});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return pen_down(d.file("ref.log"));
  }
  // Both sessions together against the reference: the same raster, the same ink length
  // within 0.2 % (one move's touch-down; a mark drawn twice or lost is far more).
  void expect_same_drawing(const std::vector<burin::sim::LoggedMove>& ref,
                           const std::vector<burin::sim::LoggedMove>& a,
                           const std::vector<burin::sim::LoggedMove>& b) {
    auto both = a;
    both.insert(both.end(), b.begin(), b.end());
    EXPECT_GE(iou(axi_, both, ref), 0.99);
    EXPECT_NEAR(ink_mm(both), ink_mm(ref), 0.002 * ink_mm(ref))
        << "session 1 " << ink_mm(a) << " mm, session 2 " << ink_mm(b) << " mm";
  }
  burin::MachineProfile axi_;
};

// The link closes mid-job (the board, self-powered, runs out what it had taken): the message
// names the last line the board certainly completed and its steps, the journal's certain
// count is at most the line the board stands at, the pen is as that line left it (nothing
// can lift it over a closed link), and --resume from the board's QS completes the drawing.
TEST_F(EbbSession, UnplugNamesTheLastCompletedMoveAndResumeCompletes) {
  TempDir d("ebbunplug");
  const auto ref = reference(d);
  Board a = start_board(axi_, d.file("a.log"), burin::sim::Faults{.drop_after = 900});
  const RunResult r1 = plot(*a.emu, kAxi, d);
  ASSERT_EQ(r1.exit_code, 3) << r1.err;
  EXPECT_TRUE(contains(r1.err, "disconnected")) << r1.err;
  EXPECT_TRUE(contains(r1.err, "certainly completed job line")) << r1.err;
  EXPECT_TRUE(contains(r1.err, "--resume")) << r1.err;
  const long long at[2] = {a.device->steps(0), a.device->steps(1)};
  const std::vector<JobLine> job = job_lines(d.file("job.out"));
  // The lines that end where the board stands: the pen state after one of them is the
  // board's (a move and the pen changes right after it share the position).
  bool pen_known = false, pen_matches = false;
  std::size_t board_line = 0;
  for (std::size_t k = 0; k < job.size(); ++k)
    if (job[k].end[0] == at[0] && job[k].end[1] == at[1]) {
      pen_known = true;
      pen_matches |= job[k].pen_down == a.device->pen_touching();
      board_line = std::max(board_line, k + 1);
    }
  ASSERT_TRUE(pen_known) << "the board stands at " << at[0] << "," << at[1]
                         << ", on no job line's end";
  EXPECT_TRUE(pen_matches);
  burin::plotter::JournalState state;
  std::string message;
  ASSERT_TRUE(burin::plotter::read_journal(d.file("job.out.journal"), &state, &message)) << message;
  EXPECT_FALSE(state.complete());
  EXPECT_GT(state.certain, 0u);
  EXPECT_LE(state.certain, board_line);
  const std::string certain = "job line " + std::to_string(state.certain) + " of";
  EXPECT_TRUE(contains(r1.err, certain)) << r1.err;
  Board b = start_board(axi_, d.file("b.log"), {}, {}, at);
  const RunResult r2 = plot(*b.emu, kAxi, d, {"--resume"});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const auto end = job_end_steps(d.file("job.out"));
  EXPECT_EQ(b.device->steps(0), end[0]);
  EXPECT_EQ(b.device->steps(1), end[1]);
  EXPECT_FALSE(b.device->pen_touching());
  expect_same_drawing(ref, pen_down(d.file("a.log")), pen_down(d.file("b.log")));
}

// Pen-down ink (mm) of job lines [from, to) of a job file.
double job_ink(const std::vector<JobLine>& job, std::size_t from, std::size_t to) {
  double mm = 0;
  for (std::size_t k = std::max<std::size_t>(from, 1); k < std::min(to, job.size()); ++k)
    if (job[k - 1].pen_down && job[k].name != "SP") {
      const double d1 = double(job[k].end[0] - job[k - 1].end[0]);
      const double d2 = double(job[k].end[1] - job[k - 1].end[1]);
      mm += std::hypot((d1 + d2) / 160, (d1 - d2) / 160);
    }
  return mm;
}

// The board reboots mid-job: the streamer names it, the pen is up, and after the carriage is
// put back at its home corner (a fresh board at 0,0) --resume completes the drawing. The
// reboot lost the board's count, so the lines answered but not known to be done (journal:
// acked minus certain) are drawn again: nothing is lost, and nothing else is drawn twice.
TEST_F(EbbSession, BoardResetIsNamedThePenIsUpAndResumeFromHomeCompletes) {
  TempDir d("ebbreset");
  const auto ref = reference(d);
  Board a = start_board(axi_, d.file("a.log"), burin::sim::Faults{.reset_at = 800});
  const RunResult r1 = plot(*a.emu, kAxi, d, {"--stall-timeout", "2"});
  ASSERT_EQ(r1.exit_code, 4) << r1.err;
  EXPECT_TRUE(contains(r1.err, "the board reset")) << r1.err;
  EXPECT_TRUE(contains(r1.err, "home corner by hand")) << r1.err;
  EXPECT_FALSE(a.device->pen_touching());
  EXPECT_EQ(a.device->steps(0), 0);  // the reboot lost the count
  EXPECT_EQ(a.device->steps(1), 0);
  burin::plotter::JournalState state;
  std::string message;
  ASSERT_TRUE(burin::plotter::read_journal(d.file("job.out.journal"), &state, &message)) << message;
  const auto da = pen_down(d.file("a.log"));
  ASSERT_GT(da.size(), 100u);
  ASSERT_LT(da.size(), ref.size());
  Board b = start_board(axi_, d.file("b.log"));  // homed by hand
  const RunResult r2 = plot(*b.emu, kAxi, d, {"--resume"});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const auto end = job_end_steps(d.file("job.out"));
  EXPECT_EQ(b.device->steps(0), end[0]);
  EXPECT_EQ(b.device->steps(1), end[1]);
  const auto db = pen_down(d.file("b.log"));
  auto both = da;
  both.insert(both.end(), db.begin(), db.end());
  EXPECT_GE(iou(axi_, both, ref), 0.99);
  const double uncertain = job_ink(job_lines(d.file("job.out")), state.certain, state.acked + 1);
  const double twice = ink_mm(both) - ink_mm(ref);
  EXPECT_GE(twice, -0.002 * ink_mm(ref)) << "ink lost";
  EXPECT_LE(twice, uncertain + 0.002 * ink_mm(ref))
      << "session 1 " << ink_mm(da) << " mm, session 2 " << ink_mm(db) << " mm";
  std::printf("reset: lines %zu..%zu uncertain (%.1f mm), drawn twice %.1f mm of %.1f mm\n",
              state.certain, state.acked, uncertain, twice, ink_mm(ref));
}

// V picks the syntax of a streamed job: a 2.5.0 board (no LM) gets SM moves, a 3.0.2 board LM
// moves, from the same profile; both end on the job's own step sums.
TEST_F(EbbSession, TheBoardsFirmwareChoosesLmOrSmForAStreamedJob) {
  for (const char* firmware : {"2.5.0", "3.0.2"}) {
    TempDir d(std::string("ebbfw") + firmware);
    burin::sim::EbbDeviceConfig cfg;
    cfg.firmware = firmware;
    Board b = start_board(axi_, d.file("b.log"), {}, cfg);
    const RunResult r = plot(*b.emu, kAxi, d);
    ASSERT_EQ(r.exit_code, 0) << firmware << ": " << r.err;
    const bool old = std::string(firmware) == "2.5.0";
    EXPECT_EQ(count_lines(d.file("job.out"), "LM") == 0, old) << firmware;
    EXPECT_EQ(count_lines(d.file("job.out"), "SM") > 1000, old) << firmware;
    const auto end = job_end_steps(d.file("job.out"));
    EXPECT_EQ(b.device->steps(0), end[0]) << firmware;
    EXPECT_EQ(b.device->steps(1), end[1]) << firmware;
    EXPECT_GT(pen_down(d.file("b.log")).size(), 1000u) << firmware;
  }
}

// A written job: ebb_firmware in the profile picks the syntax; the newest firmware writes
// what the shipped profile writes; a version that is not one is refused, naming the key, and
// no file is written.
TEST_F(EbbSession, AProfilesFirmwareVersionChoosesTheSyntaxOfTheJobFile) {
  TempDir d("ebbfwfile");
  auto write = [&](const std::string& profile, const std::string& out) {
    return run_burin({"ebb", kScene, "--machine", profile, "-o", d.file(out), "-q"}, kTimeout);
  };
  ASSERT_EQ(write(kAxi, "shipped.ebb").exit_code, 0);
  ASSERT_EQ(write(profile_with(d, "ebb_firmware", "\"2.5.0\""), "old.ebb").exit_code, 0);
  ASSERT_EQ(write(profile_with(d, "ebb_firmware", "\"3.0.2\""), "new.ebb").exit_code, 0);
  EXPECT_EQ(count_lines(d.file("old.ebb"), "LM"), 0u);
  EXPECT_GT(count_lines(d.file("old.ebb"), "SM"), 1000u);
  EXPECT_EQ(read_text(d.file("new.ebb")), read_text(d.file("shipped.ebb")));
  EXPECT_EQ(job_end_steps(d.file("old.ebb")), job_end_steps(d.file("shipped.ebb")));
  const RunResult bad = write(profile_with(d, "ebb_firmware", "\"new\""), "bad.ebb");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_TRUE(contains(bad.err, "ebb_firmware")) << bad.err;
  EXPECT_FALSE(std::ifstream(d.file("bad.ebb")).good());
}

// Two pens: burin stops at the pen change with the pen up and says which pen to load; nobody
// continues, so the --pause-limit bound ends the wait (exit 130) with only the first pen's
// marks drawn (the scene is the default one with its sphere given pen 2).
TEST_F(EbbSession, APenChangeWaitsWithThePenUpAndItsWaitIsBounded) {
  TempDir d("ebbpens");
  const double whole = ink_mm(reference(d));
  std::string scene = read_text(kScene);
  const std::size_t at = scene.find("{\"name\":\"sphere\",");
  ASSERT_NE(at, std::string::npos);
  scene.insert(at + 1, "\"pen\":2,");
  std::ofstream(d.file("two-pens.json")) << scene;
  // The AxiDraw profile with a second pen to change to.
  const std::string two_pens = d.file("axidraw-two-pens.toml");
  std::ofstream(two_pens) << read_text(kAxi)
                          << "\n[[pen]]\nnumber = 2\nname = \"red 0.3\"\nnib_width = 0.3\n"
                             "colour = \"#c00000\"\n";
  Board b = start_board(axi_, d.file("b.log"));
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult r =
      run_burin({"plot", d.file("two-pens.json"), "--machine", two_pens, "--port",
                 b.emu->device_path(), "-o", d.file("job.out"), "--pause-limit", "1", "-q"},
                kTimeout);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  b.emu->wait_idle(std::chrono::seconds(10));
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_TRUE(contains(r.err, "pen change: load pen ")) << r.err;
  EXPECT_TRUE(contains(r.err, "nobody continued after the pen change within 1 s")) << r.err;
  EXPECT_LT(s, 30);
  EXPECT_FALSE(b.device->pen_touching());
  b.emu->stop();
  const double drawn = ink_mm(pen_down(d.file("b.log")));
  EXPECT_GT(drawn, 0.05 * whole);  // one pen's marks, not the other's
  EXPECT_LT(drawn, 0.95 * whole);
}

}  // namespace
