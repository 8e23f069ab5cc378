// HPGL streaming: ESC.B polling and XON/XOFF, ESC.E checks, against a device on a real pty.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "burin/plotter/hpgl_streamer.hpp"
#include "fake_devices.hpp"

namespace bp = burin::plotter;
using burin::test::FakeHpgl;
using burin::test::HpglConfig;

namespace {
std::vector<burin::machine::OutputLine> hpgl_job(int marks) {
  std::vector<burin::machine::OutputLine> lines = {{"IN;", -1}, {"SP1;", -1}};
  for (int m = 0; m < marks; ++m) {
    lines.push_back({"PU" + std::to_string(m * 40) + "," + std::to_string(m * 13) + ";", m});
    lines.push_back({"PD" + std::to_string(m * 40 + 400) + "," + std::to_string(m * 13) + "," +
                         std::to_string(m * 40 + 400) + "," + std::to_string(m * 13 + 400) + ";",
                     m});
  }
  lines.push_back({"PU;", -1});
  lines.push_back({"SP0;", -1});
  return lines;
}

// What the device consumed, less the "OA;" checkpoints the streamer adds (their answers are
// how it knows lines were executed); the job's last line must carry one.
std::string without_checkpoints(std::string consumed) {
  EXPECT_GE(consumed.size(), 4u);
  EXPECT_EQ(consumed.substr(consumed.size() - 4), "OA;\n") << "the end was not confirmed";
  for (std::size_t at; (at = consumed.find("OA;")) != std::string::npos;) consumed.erase(at, 3);
  return consumed;
}

std::string joined(const std::vector<burin::machine::OutputLine>& lines) {
  std::string s;
  for (const auto& l : lines) s += l.text + "\n";
  return s;
}

bp::StreamReport stream(FakeHpgl& device, const std::vector<burin::machine::OutputLine>& lines,
                        burin::machine::Flow flow, bp::HpglOptions options) {
  bp::OpenResult r = bp::open_port({device.path(), 9600, flow});
  EXPECT_EQ(r.status, bp::PortStatus::ok) << r.message;
  if (!r.port) return {};
  return bp::stream_hpgl(*r.port, lines, options, {});
}
}  // namespace

TEST(HpglStreamer, EscBPollingNeverOverflowsTheBuffer) {
  FakeHpgl device({.buffer = 256, .byte_us = 100});
  const auto lines = hpgl_job(60);
  const bp::StreamReport r =
      stream(device, lines, burin::machine::Flow::none, {.flow = bp::HpglFlow::esc_b_polling});
  ASSERT_EQ(r.status, bp::StreamStatus::ok) << r.message;
  EXPECT_EQ(without_checkpoints(device.consumed()), joined(lines));
  EXPECT_EQ(device.overflows(), 0);
  EXPECT_GT(device.esc_b_queries(), 5);
  EXPECT_EQ(r.rx_buffer, 256u);
  EXPECT_EQ(r.lines_certain, lines.size());
}

TEST(HpglStreamer, XonXoffThroughThePortStopsTheHost) {
  FakeHpgl device({.buffer = 256, .byte_us = 100, .xon_xoff = true});
  const auto lines = hpgl_job(60);
  const bp::StreamReport r = stream(device, lines, burin::machine::Flow::xon_xoff,
                                    {.flow = bp::HpglFlow::port_flow_control});
  ASSERT_EQ(r.status, bp::StreamStatus::ok) << r.message;
  EXPECT_EQ(without_checkpoints(device.consumed()), joined(lines));
  EXPECT_GT(device.xoffs(), 0);  // the device really had to stop us
  // Bytes already queued in the kernel when XOFF arrived still land (more of them when the
  // machine is busy), but the host stops: what arrives after XOFF stays inside the 3/4 of the
  // buffer the device had filled to, far below the control run's whole remaining job.
  EXPECT_LE(device.bytes_after_xoff(), 192);
}

TEST(HpglStreamer, WithoutFlowControlTheHostIgnoresXoff) {
  // The control experiment for the test above: the same job on a port without XON/XOFF.
  FakeHpgl device({.buffer = 256, .byte_us = 100, .xon_xoff = true});
  const auto lines = hpgl_job(60);
  stream(device, lines, burin::machine::Flow::none, {.flow = bp::HpglFlow::port_flow_control});
  EXPECT_GT(device.bytes_after_xoff(), 200);
}

TEST(HpglStreamer, EscEErrorStopsTheJob) {
  FakeHpgl device({.buffer = 256, .byte_us = 50, .error_at = 30});
  const auto lines = hpgl_job(60);
  const bp::StreamReport r =
      stream(device, lines, burin::machine::Flow::none, {.flow = bp::HpglFlow::esc_b_polling});
  ASSERT_EQ(r.status, bp::StreamStatus::device_error) << r.message;
  EXPECT_EQ(r.device_code, 15);
  EXPECT_NE(r.message.find("framing error"), std::string::npos) << r.message;
}

TEST(HpglStreamer, EscEAfterSetupCatchesABadSetup) {
  FakeHpgl device({.buffer = 256, .byte_us = 50, .error_at = 1});
  const bp::StreamReport r = stream(device, hpgl_job(5), burin::machine::Flow::none,
                                    {.flow = bp::HpglFlow::esc_b_polling});
  ASSERT_EQ(r.status, bp::StreamStatus::device_error) << r.message;
  EXPECT_NE(r.message.find("after the setup"), std::string::npos) << r.message;
  EXPECT_EQ(r.lines_acked, 2u);  // nothing beyond the setup was sent
}

TEST(HpglStreamer, EscBPollingNeedsAnAnswer) {
  FakeHpgl device({.answer_esc_b = false});
  const bp::StreamReport r = stream(device, hpgl_job(5), burin::machine::Flow::none,
                                    {.flow = bp::HpglFlow::esc_b_polling, .reply_timeout_ms = 300});
  EXPECT_EQ(r.status, bp::StreamStatus::connect_failed) << r.message;
  EXPECT_NE(r.message.find("ESC.B"), std::string::npos) << r.message;
}

TEST(HpglStreamer, IoErrorTable) {
  EXPECT_STREQ(bp::hpgl_io_error_description(16), "input buffer has overflowed");
  EXPECT_STREQ(bp::hpgl_io_error_description(99), "unknown I/O error");
}

// A plotter that answers ESC.B but stops consuming (its last instruction never terminated):
// burin must end with "stalled" within the bound, not wait for the 10 min completion timeout.
// Polling waits for room or for the drain; with XON/XOFF the plotter's XOFF holds our write.
TEST(HpglStreamer, APlotterThatStopsConsumingEndsAsStalledWithinTheBound) {
  const auto lines = hpgl_job(60);
  for (const bool xon_xoff : {false, true}) {
    SCOPED_TRACE(xon_xoff ? "xon-xoff" : "esc-b polling");
    FakeHpgl device(
        {.buffer = 256, .byte_us = 100, .xon_xoff = xon_xoff, .stop_consuming_after = 700});
    const auto t0 = std::chrono::steady_clock::now();
    const bp::StreamReport r = stream(
        device, lines, xon_xoff ? burin::machine::Flow::xon_xoff : burin::machine::Flow::none,
        {.flow = xon_xoff ? bp::HpglFlow::port_flow_control : bp::HpglFlow::esc_b_polling,
         .xoff_reply_timeout_ms = 1500,
         .stall_ms = 1000});
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.status, bp::StreamStatus::stalled) << r.message;
    // The stall bound (1 s; 1.5 s for a write held by XOFF), then ESC.K and PU; are sent, each
    // write given at most 1 s (held by the XOFF too, here).
    EXPECT_LT(s, 1.5 + 2.0 + 1.5) << "bounded";
    EXPECT_LT(r.lines_acked, lines.size());
    std::printf("%s: stalled after %.2f s: %s\n", xon_xoff ? "xon-xoff" : "esc-b", s,
                r.message.c_str());
  }
}
