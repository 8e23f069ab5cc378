// The EBB dialect through the burin executable: `burin plot --machine axidraw-v3` on the
// built-in EBB emulator against `burin preview` (raster IoU), `burin plot --port` to an
// EiBotBoard emulator on a pty (its final QS against the job file's own step sums), and each
// fault (PRG button, lost byte, power loss, unplug) ending with the pen up and a message
// naming it, then `--resume` finishing the drawing with no mark lost or drawn twice.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include "burin/machine/profile.hpp"
#include "burin/sim/ebb_device.hpp"
#include "burin/sim/emulator.hpp"
#include "burin/sim/raster.hpp"
#include "e2e_support.hpp"
#include "ebb_support.hpp"
#include "png_ink.hpp"
#include "run_burin.hpp"

namespace {

using namespace burin::test::e2e;
using burin::test::run_burin;
using burin::test::RunResult;
using burin::test::TempDir;
using namespace burin::test::ebb;

const std::string kAxi = std::string(BURIN_SOURCE_DIR) + "/configs/machines/axidraw-v3.toml";

class EbbPlotE2E : public ::testing::Test {
 protected:
  void SetUp() override { axi_ = burin::load_machine_profile(kAxi); }
  burin::MachineProfile axi_;
};

TEST_F(EbbPlotE2E, MainJobOnTheBuiltInEbbEmulatorMatchesThePreview) {
  TempDir d("ebbmain");
  const RunResult p = run_burin({"plot", kScene, "--machine", "axidraw-v3", "--preview",
                                 d.file("plot.png"), "--journal", d.file("j"), "-q"},
                                kTimeout);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const RunResult v = run_burin(
      {"preview", kScene, "--machine", "axidraw-v3", "-o", d.file("preview.png"), "-q"}, kTimeout);
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const double iou = burin::test::plot_preview_iou(d.file("plot.png"), d.file("preview.png"));
  EXPECT_GE(iou, 0.99);
  std::printf("axidraw-v3 plot vs preview: IoU %.4f\n", iou);
}

TEST_F(EbbPlotE2E, PlotToTheBoardOnAPtyEndsOnTheJobsStepPositionWithThePenUp) {
  TempDir d("ebbport");
  Board b = start_board(axi_, d.file("a.log"));
  const RunResult r = plot(*b.emu, kAxi, d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto end = job_end_steps(d.file("job.out"));
  EXPECT_EQ(b.device->steps(0), end[0]);
  EXPECT_EQ(b.device->steps(1), end[1]);
  EXPECT_FALSE(b.device->pen_touching());
  EXPECT_GT(pen_down(d.file("a.log")).size(), 1000u);
}

// `burin stats` and `burin plot --dry-run` estimate an EBB job by the planner: within 2 % of
// the time the board's ISR spends on it (moves and pen delays, idle time not counted).
TEST_F(EbbPlotE2E, StatsAndDryRunEstimateTheBoardsTime) {
  TempDir d("ebbtime");
  const RunResult st = run_burin({"stats", kScene, "--machine", "axidraw-v3"}, kTimeout);
  ASSERT_EQ(st.exit_code, 0) << st.err;
  const std::size_t at = st.out.find("estimated time");
  ASSERT_NE(at, std::string::npos) << st.out;
  const std::size_t paren = st.out.find('(', at);
  ASSERT_NE(paren, std::string::npos) << st.out;
  const double estimate = std::atof(st.out.c_str() + paren + 1);
  const RunResult dry =
      run_burin({"plot", kScene, "--machine", "axidraw-v3", "--dry-run"}, kTimeout);
  ASSERT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_TRUE(contains(dry.out, "estimated plot time 0:01:")) << dry.out;
  Board b = start_board(axi_, "");
  const RunResult r = plot(*b.emu, kAxi, d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double board = b.device->busy_seconds();
  EXPECT_NEAR(estimate, board, 0.02 * board);
  std::printf("axidraw-v3 default scene: estimate %.1f s, board %.2f s\n", estimate, board);
}

// Session 1 on a faulty board, then --resume on the same board (its motors where they
// stopped): the pen is up after session 1, its message names the fault, and both sessions
// together draw the uninterrupted reference (IoU) with no segment drawn twice.
void fault_then_resume(const burin::MachineProfile& m, burin::sim::Faults faults,
                       burin::sim::EbbDeviceConfig cfg, int exit_code, const std::string& word) {
  TempDir d("ebbfault");
  {
    Board ref = start_board(m, d.file("ref.log"));
    const RunResult r = plot(*ref.emu, kAxi, d, {"--journal", d.file("ref.journal")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto ref = pen_down(d.file("ref.log"));
  long long at[2] = {0, 0};
  {
    Board a = start_board(m, d.file("a.log"), faults, cfg);
    const RunResult r1 = plot(*a.emu, kAxi, d, {"--stall-timeout", "3"});
    ASSERT_EQ(r1.exit_code, exit_code) << r1.err;
    EXPECT_TRUE(contains(r1.err, word)) << r1.err;
    EXPECT_TRUE(contains(r1.err, "--resume")) << r1.err;
    // Over a closed link nothing can lift the pen: the board ends as its last line left it.
    if (word != "disconnected") {
      EXPECT_FALSE(a.device->pen_touching());
    }
    at[0] = a.device->steps(0), at[1] = a.device->steps(1);
  }
  const auto da = pen_down(d.file("a.log"));
  ASSERT_LT(da.size(), ref.size());  // the fault came mid-job
  Board b = start_board(m, d.file("b.log"), {}, {}, at);
  const RunResult r2 = plot(*b.emu, kAxi, d, {"--resume"});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const auto end = job_end_steps(d.file("job.out"));
  EXPECT_EQ(b.device->steps(0), end[0]);
  EXPECT_EQ(b.device->steps(1), end[1]);
  auto both = da;
  const auto db = pen_down(d.file("b.log"));
  both.insert(both.end(), db.begin(), db.end());
  EXPECT_GE(iou(m, both, ref), 0.99);
  // Ink length: the reference's, within the touch-down of one move (nothing drawn twice).
  auto length = [](const std::vector<burin::sim::LoggedMove>& v) {
    double mm = 0;
    for (const auto& x : v) mm += std::hypot(x.to.x - x.from.x, x.to.y - x.from.y);
    return mm;
  };
  EXPECT_NEAR(length(both), length(ref), 0.002 * length(ref))
      << "session 1 " << length(da) << " mm, session 2 " << length(db) << " mm";
}

TEST_F(EbbPlotE2E, PrgButtonPausesWithThePenUpAndResumeCompletes) {
  burin::sim::EbbDeviceConfig cfg;
  cfg.button_at = 20;  // s of motion
  fault_then_resume(axi_, {}, cfg, 3, "PRG button");
}

TEST_F(EbbPlotE2E, LostByteIsCaughtByTheChecksumAndResumeCompletes) {
  fault_then_resume(axi_, burin::sim::Faults{.lose_byte_at = 20000}, {}, 4, "Checksum");
}

TEST_F(EbbPlotE2E, PowerLossStopsWithAMessageAndResumeCompletes) {
  burin::sim::EbbDeviceConfig cfg;
  cfg.power_loss_at = 20;
  fault_then_resume(axi_, {}, cfg, 3, "power");
}

TEST_F(EbbPlotE2E, UnplugEndsTheSessionAndResumeCompletesFromTheBoardsPosition) {
  fault_then_resume(axi_, burin::sim::Faults{.drop_after = 600}, {}, 3, "disconnected");
}

}  // namespace
