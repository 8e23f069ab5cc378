// The emulator over a real pty (openpty): what a streamer on the slave side sees.
#include <gtest/gtest.h>

#include <chrono>
#include <deque>
#include <fstream>
#include <thread>

#include "burin/sim/emulator.hpp"
#include "burin/sim/move_log.hpp"
#include "pty_host.hpp"

namespace burin::sim {
namespace {

using test::PtyHost;
using namespace std::chrono_literals;

MachineProfile grbl_machine() {
  MachineProfile m;
  m.name = "pty-grbl";
  m.travel_x = 300;
  m.travel_y = 300;
  m.rx_buffer = 128;
  return m;
}

MachineProfile hpgl_machine() {
  MachineProfile m;
  m.name = "pty-7475a";
  m.dialect = Dialect::hpgl;
  m.rx_buffer = 1024;
  m.flow_control = burin::machine::Flow::xon_xoff;
  m.pen_up_delay = m.pen_down_delay = 0.01;
  m.acceleration = 4000;  // mm/s^2, as in configs/machines/hp7475a.toml
  PaperProfile a4;
  a4.hpgl_x_max = 11040;
  a4.hpgl_y_max = 7721;
  a4.hpgl_rotate = true;
  m.papers = {a4};
  return m;
}

std::unique_ptr<Emulator> start(const MachineProfile& m, EmulatorOptions o) {
  return Emulator::start(m, o);
}

TEST(EmulatorPty, GrblAnswersOverThePty) {
  EmulatorOptions o;
  o.speed = 0;
  auto emu = start(grbl_machine(), o);
  ASSERT_EQ(emu->device_path().rfind("/dev/pts/", 0), 0u);
  PtyHost host(emu->device_path());
  EXPECT_EQ(host.read_line(2000), "Grbl 1.1h ['$' for help]");
  host.write_all("G0 X10 Y10\n");
  EXPECT_EQ(host.read_line(2000), "ok");
  host.write_all("?");
  // The first report after power-up carries WCO (report.c's refresh counter starts at 0).
  EXPECT_EQ(host.read_line(2000), "<Idle|MPos:10.000,10.000,0.000|FS:0,0|WCO:0.000,0.000,0.000>");
  host.write_all("?");
  EXPECT_EQ(host.read_line(2000), "<Idle|MPos:10.000,10.000,0.000|FS:0,0|Ov:100,100,100>");
  host.write_all("G5\n");
  EXPECT_EQ(host.read_line(2000), "error:20");
  EXPECT_EQ(emu->stats().lines_received, 2);
}

TEST(EmulatorPty, RxOverflowLosesBytesLikeTheRealBoard) {
  EmulatorOptions o;
  o.speed = 1;  // slow moves: the planner fills, the parser stops, the RX buffer fills
  auto emu = start(grbl_machine(), o);
  PtyHost host(emu->device_path());
  host.read_line(2000);
  std::string job;
  const int lines = 60;
  for (int i = 0; i < lines; ++i) job += "G1 X" + std::to_string(100 + i) + " F60\n";
  host.write_all(job);  // no character counting: everything at once
  const std::string answers = host.read_for(500);
  const EmulatorStats s = emu->stats();
  EXPECT_GT(s.bytes_lost, 0);
  EXPECT_EQ(s.max_rx_bytes, 128);
  EXPECT_EQ(s.bytes_received + s.bytes_lost, static_cast<long>(job.size()));
  long oks = 0;
  for (std::size_t p = 0; (p = answers.find("ok", p)) != std::string::npos; ++p) ++oks;
  EXPECT_LT(oks, lines);
}

// A character-counting host (grbl's stream.py): at most 128 bytes unanswered.
void stream_counting(PtyHost& host, const std::vector<std::string>& lines, int rx = 128) {
  std::deque<std::size_t> in_flight;
  std::size_t used = 0, next = 0, answered = 0;
  while (answered < lines.size()) {
    while (next < lines.size() && used + lines[next].size() + 1 <= static_cast<std::size_t>(rx)) {
      host.write_all(lines[next] + "\n");
      in_flight.push_back(lines[next].size() + 1);
      used += lines[next].size() + 1;
      ++next;
    }
    const std::string answer = host.read_line(5000);
    ASSERT_TRUE(answer == "ok" || answer.rfind("error:", 0) == 0) << answer;
    used -= in_flight.front();
    in_flight.pop_front();
    ++answered;
  }
}

TEST(EmulatorPty, CharacterCountingLosesNothingAndTheLogNamesSourceLines) {
  const std::string dir = ::testing::TempDir();
  EmulatorOptions o;
  o.speed = 20;
  o.baud = 115200;
  o.log_path = dir + "pty_moves.log";
  o.png_path = dir + "pty_drawn.png";
  auto emu = start(grbl_machine(), o);
  PtyHost host(emu->device_path());
  host.read_line(2000);
  std::vector<std::string> lines = {"G21", "G90", "M5", "G0 X10 Y10", "M3 S1000"};
  for (int i = 1; i <= 60; ++i)
    lines.push_back("G1 X" + std::to_string(10 + i) + " Y" + std::to_string(10 + (i % 2) * 5) +
                    " F3000");
  lines.push_back("M5");
  stream_counting(host, lines);
  ASSERT_TRUE(emu->wait_idle(10s));
  const EmulatorStats s = emu->stats();
  EXPECT_EQ(s.bytes_lost, 0);
  EXPECT_EQ(s.lines_received, static_cast<long>(lines.size()));
  EXPECT_LE(s.max_planner_blocks, 15);
  emu->stop();
  const auto log = read_move_log(o.log_path);
  ASSERT_FALSE(log.empty());
  long drawn = 0;
  for (const LoggedMove& m : log) {
    ASSERT_GE(m.source_line, 4);
    ASSERT_LE(m.source_line, static_cast<long>(lines.size()));
    if (m.pen_down && m.from.x != m.to.x) {
      ++drawn;
      // Line k (1-based) is "G1 X<10+k-5> ...": the move ends where that line said.
      EXPECT_DOUBLE_EQ(m.to.x, 10.0 + static_cast<double>(m.source_line - 5));
    }
  }
  EXPECT_EQ(drawn, 60);
  std::ifstream png(o.png_path, std::ios::binary);
  EXPECT_TRUE(png.good());
}

TEST(EmulatorPty, BaudPacesTheLine) {
  EmulatorOptions o;
  o.speed = 0;
  o.baud = 9600;  // 960 bytes/s
  auto emu = start(grbl_machine(), o);
  PtyHost host(emu->device_path());
  host.read_line(2000);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> lines(20, "(padding comment 30 bytes...)");  // 600 bytes
  stream_counting(host, lines);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(seconds, 0.5) << "600 bytes at 960 bytes/s cannot arrive faster";
  EXPECT_EQ(emu->stats().bytes_lost, 0);
}

TEST(EmulatorPty, DropAfterHangsUpTheLink) {
  EmulatorOptions o;
  o.speed = 0;
  o.faults.drop_after = 2;
  auto emu = start(grbl_machine(), o);
  PtyHost host(emu->device_path());
  host.read_line(2000);
  host.write_all("G0 X1\nG0 X2\nG0 X3\n");
  EXPECT_EQ(host.read_line(2000), "ok");
  EXPECT_EQ(host.read_line(2000), "ok");
  EXPECT_EQ(host.read_line(2000), "<hangup>");
  EXPECT_TRUE(emu->stats().link_dropped);
}

TEST(EmulatorPty, EscBAnswersTheFreeBufferOverThePty) {
  EmulatorOptions o;
  o.speed = 0;
  auto emu = start(hpgl_machine(), o);
  PtyHost host(emu->device_path());
  host.write_all("\x1b.B");
  EXPECT_EQ(host.read_for(2000, "\r"), "1024\r");
  host.write_all("IN;SP1;QQ;");
  for (int i = 0; i < 400 && emu->stats().bytes_received < 10; ++i)
    std::this_thread::sleep_for(5ms);
  ASSERT_TRUE(emu->wait_idle(2s));  // ESC.E acts at once: the error exists once QQ has run
  host.write_all("\x1b.E");
  EXPECT_EQ(host.read_for(2000, "\r"), "1\r");
}

std::string hpgl_job(int instructions) {
  std::string job = "IN;SP1;\n";
  for (int i = 0; i < instructions; ++i)
    job += "PD" + std::to_string(1000 + (i % 2) * 400) + "," + std::to_string(1000 + i) + ";\n";
  return job + "PU;SP0;\n";
}

TEST(EmulatorPty, XonXoffStopsAndRestartsTheSender) {
  EmulatorOptions o;
  o.speed = 200;
  auto emu = start(hpgl_machine(), o);
  PtyHost host(emu->device_path(), /*kernel_xon_xoff=*/true);
  const std::string job = hpgl_job(600);  // ~8 KB, eight buffers' worth
  ASSERT_GT(job.size(), 6000u);
  for (std::size_t p = 0; p < job.size(); p += 64)
    host.write_all(job.substr(p, 64));  // blocks on XOFF
  const bool idle = emu->wait_idle(30s);
  const EmulatorStats s = emu->stats();
  ASSERT_TRUE(idle) << s.bytes_received << " received, " << s.lines_received << " lines, "
                    << s.xoff_sent << " XOFF, " << s.xon_sent << " XON, " << s.moves_executed
                    << " moves";
  EXPECT_GE(s.xoff_sent, 1);
  EXPECT_GE(s.xon_sent, 1);
  EXPECT_EQ(s.bytes_lost, 0);
  EXPECT_EQ(s.bytes_received, static_cast<long>(job.size()));
  EXPECT_LE(s.max_rx_bytes, 1024);
  EXPECT_EQ(s.lines_received, 602);
}

TEST(EmulatorPty, SoftwareXonXoffSenderPausesOnXoff) {
  EmulatorOptions o;
  o.speed = 1;      // real time (~500 B/s): slower than the host even on a loaded machine
  o.baud = 115200;  // 11.5 KB/s: the host below writes slower than the line
  auto emu = start(hpgl_machine(), o);
  PtyHost host(emu->device_path());       // IXON off: the host reads XOFF/XON itself
  const std::string job = hpgl_job(200);  // 2.6 KB: more than the buffer
  bool stopped = false;
  int pauses = 0;
  for (std::size_t p = 0; p < job.size();) {
    const std::string got = host.read_for(stopped ? 20 : 0);
    for (char c : got) {
      if (c == 0x13) stopped = true, ++pauses;
      if (c == 0x11) stopped = false;
    }
    if (stopped) continue;
    // A real UART holds a few bytes in flight; the pty holds kilobytes, and a starved emulator
    // thread (a loaded machine) would let them pile up behind the XOFF margin. Keep at most
    // 32 bytes unread, as a wire would.
    for (int i = 0; i < 1000 && static_cast<long>(p) - emu->stats().bytes_received > 32; ++i)
      std::this_thread::sleep_for(1ms);
    host.write_all(job.substr(p, 16));
    p += 16;
    std::this_thread::sleep_for(2ms);  // the host's own pace (~8 KB/s)
  }
  const bool idle = emu->wait_idle(30s);
  const EmulatorStats s = emu->stats();
  ASSERT_TRUE(idle) << s.bytes_received << " received, " << s.bytes_lost << " lost, " << s.xoff_sent
                    << " XOFF, " << s.xon_sent << " XON";
  EXPECT_GE(pauses, 1);
  EXPECT_EQ(emu->stats().bytes_lost, 0);
}

TEST(EmulatorPty, IgnoringXoffOverflowsTheBuffer) {
  EmulatorOptions o;
  o.speed = 1;
  auto emu = start(hpgl_machine(), o);
  PtyHost host(emu->device_path());  // IXON off and not listening: XOFF is ignored
  host.write_all(hpgl_job(600));
  std::this_thread::sleep_for(200ms);
  EXPECT_GT(emu->stats().bytes_lost, 0);
  EXPECT_GE(emu->stats().xoff_sent, 1);
}

// RTS/CTS: the plotter drops CTS when nearly full and the host's driver (CRTSCTS) stops; no
// flow-control byte is on the wire. A host without CRTSCTS overflows the same plotter.
TEST(EmulatorPty, RtsCtsStopsTheSenderAndIgnoringItOverflows) {
  MachineProfile m = hpgl_machine();
  m.flow_control = burin::machine::Flow::rts_cts;
  EmulatorOptions o;
  o.speed = 200;
  const std::string job = hpgl_job(600);
  {
    auto emu = start(m, o);
    PtyHost host(emu->device_path(), false, /*kernel_rts_cts=*/true);
    for (std::size_t p = 0; p < job.size(); p += 64) host.write_all(job.substr(p, 64));
    const bool idle = emu->wait_idle(30s);
    const EmulatorStats s = emu->stats();
    ASSERT_TRUE(idle) << s.bytes_received << " received, " << s.cts_dropped << " CTS drops";
    EXPECT_GE(s.cts_dropped, 1);
    EXPECT_EQ(s.xoff_sent, 0);
    EXPECT_EQ(s.bytes_lost, 0);
    EXPECT_EQ(s.bytes_received, static_cast<long>(job.size()));
    EXPECT_EQ(host.read_for(0).find('\x13'), std::string::npos) << "no XOFF byte on the wire";
  }
  o.speed = 1;
  auto emu = start(m, o);
  PtyHost host(emu->device_path());  // CRTSCTS off: the host never stops
  host.write_all(job);
  std::this_thread::sleep_for(200ms);
  EXPECT_GT(emu->stats().bytes_lost, 0);
}

}  // namespace
}  // namespace burin::sim
