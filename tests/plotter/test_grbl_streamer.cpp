// GRBL streaming against a device played on the master side of a real pty.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>

#include "burin/plotter/grbl_streamer.hpp"
#include "fake_devices.hpp"

namespace bp = burin::plotter;
using burin::test::FakeGrbl;
using burin::test::GrblConfig;

namespace {

// A job of n lines of varying length: "G1 X<i> Y<...> F3000".
std::vector<burin::machine::OutputLine> job(int n) {
  std::vector<burin::machine::OutputLine> lines;
  for (int i = 0; i < n; ++i) {
    std::string text = "G1 X" + std::to_string(i % 97) + "." + std::to_string(i % 7) + " Y" +
                       std::to_string((i * 37) % 1000) + (i % 3 ? "" : " F3000");
    lines.push_back({text, i / 10});
  }
  return lines;
}

std::vector<std::string> texts(const std::vector<burin::machine::OutputLine>& lines,
                               std::size_t from = 0) {
  std::vector<std::string> t;
  for (std::size_t i = from; i < lines.size(); ++i) t.push_back(lines[i].text);
  return t;
}

bp::StreamReport stream(FakeGrbl& device, const std::vector<burin::machine::OutputLine>& lines,
                        bp::GrblOptions options = {}, bp::StreamHooks hooks = {}) {
  options.banner_timeout_ms = 2000;
  bp::OpenResult r = bp::open_port({device.path(), 115200});
  EXPECT_EQ(r.status, bp::PortStatus::ok) << r.message;
  if (!r.port) return {};
  return bp::stream_grbl(*r.port, lines, options, hooks);
}

// The job lines the device executed, without the streamer's own final "G4 P0" / pen up.
std::vector<std::string> job_part(std::vector<std::string> executed) {
  while (!executed.empty() && (executed.back() == "G4 P0" || executed.back() == "M5"))
    executed.pop_back();
  return executed;
}

}  // namespace

TEST(GrblStreamer, CharacterCountingFillsButNeverOverrunsTheRxBuffer) {
  FakeGrbl device({.line_ms = 1});
  const auto lines = job(300);
  const bp::StreamReport r = stream(device, lines);
  ASSERT_EQ(r.status, bp::StreamStatus::ok) << r.message;
  EXPECT_EQ(job_part(device.executed()), texts(lines));
  EXPECT_EQ(r.lines_acked, lines.size());
  EXPECT_EQ(r.lines_certain, lines.size());
  EXPECT_LE(device.max_rx_fill(), 127) << "the budget is $I's 128 minus one";
  EXPECT_GT(device.max_rx_fill(), 90);  // several lines in flight: really counting
  EXPECT_EQ(r.rx_buffer, 128u);
}

TEST(GrblStreamer, RxBudgetOverridesWhatDollarIReports) {
  FakeGrbl device({.line_ms = 1});
  const auto lines = job(200);
  const bp::StreamReport r = stream(device, lines, {.rx_budget = 60});
  ASSERT_EQ(r.status, bp::StreamStatus::ok) << r.message;
  EXPECT_EQ(job_part(device.executed()), texts(lines));
  EXPECT_LE(device.max_rx_fill(), 60);
  EXPECT_GT(device.max_rx_fill(), 40);
}

TEST(GrblStreamer, RxSizeComesFromDollarI) {
  FakeGrbl device({.rx = 64, .line_ms = 1});
  const bp::StreamReport r = stream(device, job(100));
  ASSERT_EQ(r.status, bp::StreamStatus::ok) << r.message;
  EXPECT_EQ(r.rx_buffer, 64u);
  EXPECT_LE(device.max_rx_fill(), 64);
}

TEST(GrblStreamer, SendResponseHasOneLineInFlight) {
  FakeGrbl device({.line_ms = 1});
  const auto lines = job(60);
  const bp::StreamReport r = stream(device, lines, {.protocol = bp::GrblProtocol::send_response});
  ASSERT_EQ(r.status, bp::StreamStatus::ok) << r.message;
  EXPECT_EQ(job_part(device.executed()), texts(lines));
  std::size_t longest = 0;
  for (const auto& l : lines) longest = std::max(longest, l.text.size() + 1);
  EXPECT_LE(device.max_rx_fill(), int(longest));
}

TEST(GrblStreamer, ErrorStopsWithLineNumberTextAndMeaning) {
  FakeGrbl device({.line_ms = 1, .error_at = 50});
  const auto lines = job(200);
  const bp::StreamReport r = stream(device, lines);
  ASSERT_EQ(r.status, bp::StreamStatus::device_error);
  EXPECT_EQ(r.failed_line, 49);
  EXPECT_EQ(r.failed_text, lines[49].text);
  EXPECT_EQ(r.device_code, 20);
  EXPECT_NE(r.message.find("line 50"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(lines[49].text), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("Unsupported or invalid g-code"), std::string::npos) << r.message;
  EXPECT_LT(device.executed().size(), lines.size());  // stopped, not streamed to the end
  EXPECT_GE(device.holds(), 1);                       // halted: feed hold, then soft reset
  EXPECT_GE(device.resets(), 2);                      // the connect reset and the halt reset
  EXPECT_EQ(device.executed().back(), "M5");          // pen lifted last
}

TEST(GrblStreamer, ErrorCanBeSkippedWithOnErrorContinue) {
  FakeGrbl device({.line_ms = 0, .error_at = 50});
  const auto lines = job(120);
  const bp::StreamReport r = stream(device, lines, {.on_error = bp::ErrorPolicy::skip});
  ASSERT_EQ(r.status, bp::StreamStatus::ok) << r.message;
  EXPECT_EQ(r.errors_skipped, 1u);
  auto expected = texts(lines);
  expected.erase(expected.begin() + 49);
  EXPECT_EQ(job_part(device.executed()), expected);
}

TEST(GrblStreamer, AlarmStopsAndSaysWhatItMeans) {
  FakeGrbl device({.line_ms = 1, .alarm_at = 30});
  const bp::StreamReport r = stream(device, job(200));
  ASSERT_EQ(r.status, bp::StreamStatus::alarm);
  EXPECT_EQ(r.device_code, 1);
  EXPECT_NE(r.message.find("Hard limit"), std::string::npos) << r.message;
  EXPECT_LT(r.lines_acked, 30u);
}

TEST(GrblStreamer, BannerMidJobStopsAsAReset) {
  FakeGrbl device({.line_ms = 1, .reset_at = 40});
  const bp::StreamReport r = stream(device, job(200));
  ASSERT_EQ(r.status, bp::StreamStatus::device_reset);
  EXPECT_NE(r.message.find("lost"), std::string::npos) << r.message;
  EXPECT_LT(r.lines_acked, 40u);
}

TEST(GrblStreamer, GarbledReplyStopsBecauseAcksCannotBeCounted) {
  FakeGrbl device({.line_ms = 1, .garble_at = 25});
  const bp::StreamReport r = stream(device, job(200));
  ASSERT_EQ(r.status, bp::StreamStatus::garbled_reply);
  EXPECT_NE(r.message.find("\\x8b"), std::string::npos) << r.message;
  EXPECT_EQ(r.lines_acked, 24u);
}

TEST(GrblStreamer, HangUpIsDisconnectedAndNoticedQuickly) {
  FakeGrbl device({.line_ms = 1, .hangup_after = 80});
  const auto t0 = std::chrono::steady_clock::now();
  const bp::StreamReport r = stream(device, job(300));
  EXPECT_EQ(r.status, bp::StreamStatus::disconnected) << r.message;
  EXPECT_LE(r.lines_acked, 80u);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(3));
}

TEST(GrblStreamer, SilentDeviceIsADeadLink) {
  FakeGrbl device({.line_ms = 1, .silent_after = 20});
  bp::GrblOptions o;
  o.dead_link_ms = 600;
  const bp::StreamReport r = stream(device, job(200), o);
  EXPECT_EQ(r.status, bp::StreamStatus::no_response) << r.message;
  EXPECT_NE(r.message.find("dead"), std::string::npos);
}

TEST(GrblStreamer, LongMoveWithoutOkIsBusyNotDead) {
  // Line 10 takes 2 s (a long move): no ok for far longer than the dead-link time, but the
  // status polls are answered, so the streamer waits.
  FakeGrbl device({.line_ms = 0, .stall_at = 10, .stall_ms = 2000});
  bp::GrblOptions o;
  o.dead_link_ms = 700;
  o.status_period_ms = 200;
  const auto lines = job(40);
  const bp::StreamReport r = stream(device, lines, o);
  ASSERT_EQ(r.status, bp::StreamStatus::ok) << r.message;
  EXPECT_EQ(job_part(device.executed()), texts(lines));
  // Polled at most 5 times a second over the >= 2 s job.
  EXPECT_GE(device.status_queries(), 5);
  EXPECT_LE(device.status_queries(), int(5 * (r.seconds + 1)));
}

TEST(GrblStreamer, PauseSendsFeedHoldAndResumeCycleStart) {
  FakeGrbl device({.line_ms = 1});
  const auto lines = job(200);
  std::atomic<std::size_t> acked{0};
  int phase = 0;
  bp::StreamHooks hooks;
  hooks.on_progress = [&](std::size_t a, std::size_t) { acked = a; };
  hooks.poll_control = [&] {
    if (phase == 0 && acked >= 50) {
      phase = 1;
      return bp::ControlRequest::pause;
    }
    if (phase == 1 && device.holds() == 1) {
      phase = 2;
      return bp::ControlRequest::resume;
    }
    return bp::ControlRequest::none;
  };
  const bp::StreamReport r = stream(device, lines, {}, hooks);
  ASSERT_EQ(r.status, bp::StreamStatus::ok) << r.message;
  EXPECT_EQ(device.holds(), 1);
  EXPECT_EQ(device.resumes(), 1);
  EXPECT_EQ(job_part(device.executed()), texts(lines));
}

TEST(GrblStreamer, AbortHoldsResetsAndLiftsThePen) {
  FakeGrbl device({.line_ms = 1});
  std::atomic<std::size_t> acked{0};
  bp::StreamHooks hooks;
  hooks.on_progress = [&](std::size_t a, std::size_t) { acked = a; };
  hooks.poll_control = [&] {
    return acked >= 30 ? bp::ControlRequest::abort : bp::ControlRequest::none;
  };
  bp::GrblOptions o;
  o.pen_up = "M3 S0";
  const bp::StreamReport r = stream(device, job(300), o, hooks);
  ASSERT_EQ(r.status, bp::StreamStatus::aborted);
  EXPECT_NE(r.message.find("pen lifted"), std::string::npos) << r.message;
  EXPECT_GE(device.holds(), 1);
  EXPECT_GE(device.resets(), 2);
  EXPECT_EQ(device.executed().back(), "M3 S0");
  EXPECT_LT(device.executed().size(), 300u);
}

TEST(GrblStreamer, NoBannerIsAConnectFailure) {
  FakeGrbl device({.banner_on_reset = false});
  bp::OpenResult port = bp::open_port({device.path(), 115200});
  ASSERT_EQ(port.status, bp::PortStatus::ok);
  bp::GrblOptions o;
  o.banner_timeout_ms = 400;
  const bp::StreamReport r = bp::stream_grbl(*port.port, job(5), o, {});
  EXPECT_EQ(r.status, bp::StreamStatus::connect_failed);
  EXPECT_NE(r.message.find("banner"), std::string::npos);
}

TEST(GrblStreamer, ResumeSendsPreambleThenTheRest) {
  FakeGrbl device({});
  const auto lines = job(50);
  bp::GrblOptions o;
  o.first_line = 20;
  o.preamble = {"G21", "G90", "M5"};
  const bp::StreamReport r = stream(device, lines, o);
  ASSERT_EQ(r.status, bp::StreamStatus::ok) << r.message;
  auto expected = o.preamble;
  for (const auto& t : texts(lines, 20)) expected.push_back(t);
  EXPECT_EQ(job_part(device.executed()), expected);
  EXPECT_EQ(r.lines_acked, 50u);
}

TEST(GrblStreamer, SynchronisingLinesAreRecognised) {
  EXPECT_TRUE(bp::grbl_line_synchronises("G4 P0.15"));
  EXPECT_FALSE(bp::grbl_line_synchronises("M5"));  // not in laser mode nor the simulator
  EXPECT_FALSE(bp::grbl_line_synchronises("M3 S1000"));
  EXPECT_TRUE(bp::grbl_line_synchronises("m30"));
  EXPECT_FALSE(bp::grbl_line_synchronises("G1 X4 Y5"));
  EXPECT_FALSE(bp::grbl_line_synchronises("G40"));
  EXPECT_FALSE(bp::grbl_line_synchronises("G1 X1 M35"));
  int blocks = 0, rx = 0;
  EXPECT_TRUE(bp::parse_grbl_opt("[OPT:VL,15,128]", &blocks, &rx));
  EXPECT_EQ(blocks, 15);
  EXPECT_EQ(rx, 128);
  EXPECT_FALSE(bp::parse_grbl_opt("[VER:1.1h]", &blocks, &rx));
}

// Bytes lost on the way in: after line 40 nothing arrives any more, so lines stay outstanding
// while the device is still. Idle, or an empty planner (Bf:) at the same MPos under a "Run"
// state, must end the job as stalled within the bound, with the lines named, pen lifted.
TEST(GrblStreamer, OutstandingLinesOnAStillDeviceEndAsStalledWithinTheBound) {
  for (const bool always_run : {false, true}) {
    SCOPED_TRACE(always_run ? "Run with an empty planner" : "Idle");
    FakeGrbl device({.line_ms = 1, .lose_after = 40, .always_run = always_run});
    const auto t0 = std::chrono::steady_clock::now();
    const bp::StreamReport r = stream(device, job(200), {.stall_ms = 800});
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.status, bp::StreamStatus::stalled) << r.message;
    EXPECT_NE(r.message.find("never acknowledged"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("pen lifted"), std::string::npos) << r.message;
    EXPECT_LT(s, 0.8 + 2.0) << "the bound, a poll period, the halt";
    // Lines already in the RX buffer when the losses began still run: one window, no more.
    EXPECT_GE(r.lines_acked, 40u);
    EXPECT_LE(r.lines_acked, 40u + 127u / 10u);  // lines are >= 10 bytes + LF
  }
}
