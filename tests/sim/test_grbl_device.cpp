// GRBL 1.1h device behaviour in simulated time: answers, realtime commands, RX buffer, planner,
// alarms and fault injection. No pty here: time is explicit, so every case is deterministic.
#include <gtest/gtest.h>

#include <regex>

#include "burin/sim/device.hpp"

namespace burin::sim {
namespace {

MachineProfile grbl_machine() {
  MachineProfile m;
  m.name = "test-grbl";
  m.travel_x = 300;
  m.travel_y = 200;
  m.acceleration = 500;
  m.rx_buffer = 128;
  return m;
}

// Splits device output into lines (CRLF).
std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t eol; (eol = s.find("\r\n", start)) != std::string::npos; start = eol + 2)
    if (eol > start) out.push_back(s.substr(start, eol - start));
  return out;
}

struct Rig {
  explicit Rig(Faults f = {}, double speed = 0, MachineProfile m = grbl_machine())
      : device(make_device(m, f, speed)) {
    device->advance(0);
    banner = device->take_output(0);
  }
  // Sends text at time t and runs the device to time t.
  std::vector<std::string> send(const std::string& text, double t = 0) {
    device->receive(text, t);
    device->advance(t);
    return lines_of(device->take_output(t));
  }
  std::unique_ptr<Device> device;
  std::string banner;
};

TEST(GrblDevice, BannerOkAndErrorAnswers) {
  Rig rig;
  EXPECT_EQ(rig.banner, "\r\nGrbl 1.1h ['$' for help]\r\n");
  EXPECT_EQ(rig.send("G0 X10\n"), std::vector<std::string>{"ok"});
  EXPECT_EQ(rig.send("G17 G18\n"), std::vector<std::string>{"error:20"});
  EXPECT_EQ(rig.send("G0 X#\n"), std::vector<std::string>{"error:2"});
  EXPECT_EQ(rig.send(std::string(90, 'X') + "\n"), std::vector<std::string>{"error:11"});
  EXPECT_EQ(rig.send("$Z\n"), std::vector<std::string>{"error:3"});
  EXPECT_EQ(rig.send("\n"), std::vector<std::string>{"ok"});
  EXPECT_EQ(rig.device->stats().errors_sent, 4);
}

TEST(GrblDevice, FirstFeedMoveWithoutFAnswers22) {
  Rig rig;
  EXPECT_EQ(rig.send("G1 X10\n"), std::vector<std::string>{"error:22"});
}

TEST(GrblDevice, SystemCommandsReportBuildSettingsAndState) {
  Rig rig;
  const auto info = rig.send("$I\n");
  ASSERT_EQ(info.size(), 3u);
  EXPECT_EQ(info[0].rfind("[VER:1.1h", 0), 0u);
  EXPECT_EQ(info[1], "[OPT:V,15,128]");
  EXPECT_EQ(info[2], "ok");
  const auto settings = rig.send("$$\n");
  EXPECT_NE(std::find(settings.begin(), settings.end(), "$130=300"), settings.end());
  EXPECT_NE(std::find(settings.begin(), settings.end(), "$120=500"), settings.end());
  EXPECT_EQ(settings.back(), "ok");
  const auto state = rig.send("$G\n");
  EXPECT_EQ(state.front().rfind("[GC:G0 G54 G17 G21 G90", 0), 0u);
}

TEST(GrblDevice, StatusReportsParse) {
  Rig rig({}, 1.0);
  const std::regex status(
      R"(<(Idle|Run|Hold:0|Alarm)\|MPos:(-?\d+\.\d{3}),(-?\d+\.\d{3}),(-?\d+\.\d{3})\|FS:(\d+(?:\.\d+)?),(\d+)(?:\|WCO:[-\d.,]+)?(?:\|Ov:[\d,]+)?>)");
  auto report = [&](double t) {
    const auto l = rig.send("?", t);
    EXPECT_EQ(l.size(), 1u);
    std::smatch m;
    EXPECT_TRUE(std::regex_match(l.at(0), m, status)) << l.at(0);
    std::vector<std::string> fields;
    for (const auto& sub : m) fields.push_back(sub.str());
    fields.resize(7);
    return fields;
  };
  EXPECT_EQ(report(0)[1], "Idle");
  rig.send("M3 S1000\nG1 X100 F6000\n", 0.01);
  const auto running = report(0.5);  // 100 mm at 100 mm/s: moving after 0.5 s
  EXPECT_EQ(running[1], "Run");
  const double x = std::stod(running[2]);
  EXPECT_GT(x, 20);
  EXPECT_LT(x, 80);
  EXPECT_EQ(running[5], "6000");
  EXPECT_EQ(running[6], "1000");
  rig.send("!", 0.6);
  const auto held = report(1.5);
  EXPECT_EQ(held[1], "Hold:0");
  EXPECT_EQ(held[2], report(2.0)[2]) << "a held machine does not move";
  rig.send("~", 2.0);
  const auto done = report(4.0);
  EXPECT_EQ(done[1], "Idle");
  EXPECT_EQ(done[2], "100.000");
}

TEST(GrblDevice, PlannerHoldsFifteenBlocksAndOkWaitsForRoom) {
  Rig rig({}, 1.0);
  std::string job;
  for (int i = 1; i <= 20; ++i) job += "G1 X" + std::to_string(i * 10 % 300) + " F600\n";
  // Feed 5 lines at a time as a character-counting host would keep the RX buffer busy.
  std::vector<std::string> answers;
  std::size_t pos = 0;
  for (int chunk = 0; chunk < 4; ++chunk) {
    std::string part;
    for (int k = 0; k < 5; ++k) {
      const std::size_t eol = job.find('\n', pos);
      part += job.substr(pos, eol - pos + 1);
      pos = eol + 1;
    }
    for (const auto& a : rig.send(part, 0.001)) answers.push_back(a);
  }
  // 15 blocks fit the planner; the 16th line waits in the parser until a block finishes.
  EXPECT_EQ(answers.size(), 15u);
  EXPECT_EQ(rig.device->stats().max_planner_blocks, 15);
  EXPECT_GT(rig.device->rx_free(), 0);
  const auto later = rig.send("", 1.2);  // 10 mm at 10 mm/s: the first block is done after ~1 s
  EXPECT_GE(later.size(), 1u);
  EXPECT_LE(later.size(), 2u);
}

TEST(GrblDevice, BytesArrivingWhileRxIsFullAreLost) {
  Rig rig({}, 1.0);
  std::string job;
  for (int i = 0; i < 40; ++i)
    job += "G1 X" + std::to_string(10 + i) + " Y" + std::to_string(i) + " F60\n";
  const auto answers = rig.send(job, 0.001);
  const EmulatorStats& s = rig.device->stats();
  EXPECT_EQ(s.max_rx_bytes, 128);
  EXPECT_GT(s.bytes_lost, 0);
  EXPECT_EQ(s.bytes_received + s.bytes_lost, static_cast<long>(job.size()));
  EXPECT_LT(answers.size(), 40u);
}

TEST(GrblDevice, SoftLimitRaisesAlarm2UntilResetThenLocksUntilUnlock) {
  Rig rig;
  EXPECT_EQ(rig.send("G0 X310\n"),
            (std::vector<std::string>{"ALARM:2", "[MSG:Reset to continue]"}));
  EXPECT_TRUE(rig.send("G0 X1\n").empty()) << "nothing is answered before the reset";
  const auto after_reset = rig.send("\x18");
  EXPECT_EQ(after_reset,
            (std::vector<std::string>{"Grbl 1.1h ['$' for help]", "[MSG:'$H'|'$X' to unlock]"}));
  EXPECT_EQ(rig.send("G0 X1\n"), std::vector<std::string>{"error:9"});
  EXPECT_EQ(rig.send("$X\n"), (std::vector<std::string>{"[MSG:Caution: Unlocked]", "ok"}));
  EXPECT_EQ(rig.send("G0 X1\n"), std::vector<std::string>{"ok"});
  EXPECT_EQ(rig.device->stats().alarms, 1);
}

TEST(GrblDevice, SoftResetWhileMovingIsAlarm3) {
  Rig rig({}, 1.0);
  rig.send("G1 X100 F600\n", 0.01);
  const auto l = rig.send("\x18", 0.5);
  ASSERT_GE(l.size(), 2u);
  EXPECT_EQ(l[0], "ALARM:3");
  EXPECT_EQ(l[1], "Grbl 1.1h ['$' for help]");
  // The part already drawn is kept, the rest of the move is not.
  ASSERT_EQ(rig.device->executed().size(), 1u);
  EXPECT_LT(rig.device->executed()[0].to.x, 10);
}

TEST(GrblDevice, FaultInjectionByLineNumber) {
  Faults f;
  f.error_at = 2;
  f.alarm_at = 5;
  f.garble_at = 3;
  Rig rig(f);
  EXPECT_EQ(rig.send("G0 X1\n"), std::vector<std::string>{"ok"});
  EXPECT_EQ(rig.send("G0 X2\n"), std::vector<std::string>{"error:20"});
  const auto garbled = rig.send("G0 X3\n");
  ASSERT_EQ(garbled.size(), 1u);
  EXPECT_NE(garbled[0], "ok");
  EXPECT_EQ(garbled[0].size(), 2u);
  EXPECT_EQ(rig.send("G0 X4\n"), std::vector<std::string>{"ok"});
  EXPECT_EQ(rig.send("G0 X5\n").front(), "ALARM:1");

  Faults r;
  r.reset_at = 2;
  r.drop_after = 3;
  Rig rig2(r);
  rig2.send("G0 X1\n");
  EXPECT_EQ(rig2.send("G0 X2\n").front(), "Grbl 1.1h ['$' for help]") << "line 2 is lost";
  EXPECT_FALSE(rig2.device->link_closed());
  EXPECT_EQ(rig2.send("G0 X3\n"), std::vector<std::string>{"ok"});
  EXPECT_TRUE(rig2.device->link_closed());
}

TEST(GrblDevice, LatencyDelaysAnswers) {
  Faults f;
  f.latency_ms = 200;
  Rig rig(f);
  EXPECT_EQ(lines_of(rig.device->take_output(0.5)).front(), "Grbl 1.1h ['$' for help]");
  EXPECT_TRUE(rig.send("G0 X1\n", 1.0).empty());
  EXPECT_EQ(lines_of(rig.device->take_output(1.19)).size(), 0u);
  EXPECT_EQ(lines_of(rig.device->take_output(1.21)), std::vector<std::string>{"ok"});
}

TEST(GrblDevice, UnderrunsCountWhenThePlannerStarvesMidJob) {
  Rig rig({}, 1.0);
  rig.send("G1 X10 F600\n", 0.0);  // 1 s of motion
  rig.send("", 2.0);               // ran dry with nothing more received
  rig.send("G1 X20\n", 2.1);       // the job goes on: that was an underrun
  rig.send("", 4.0);
  EXPECT_EQ(rig.device->stats().planner_underruns, 1);
  // A host that keeps lines ahead of the machine causes none.
  Rig steady({}, 1.0);
  steady.send("G1 X10 F600\nG1 X20\nG1 X30\n", 0.0);
  steady.send("", 4.0);
  EXPECT_EQ(steady.device->stats().planner_underruns, 0);
}

TEST(GrblDevice, DwellWaitsForThePlannerThenAnswers) {
  Rig rig({}, 1.0);
  const auto first = rig.send("G1 X10 F600\nG4 P0.5\n", 0.0);
  EXPECT_EQ(first, std::vector<std::string>{"ok"});  // the dwell is not done yet
  EXPECT_TRUE(rig.send("", 1.2).empty());            // motion ~1 s, then 0.5 s dwell
  EXPECT_EQ(rig.send("", 1.8), std::vector<std::string>{"ok"});
}

}  // namespace
}  // namespace burin::sim

namespace burin::sim {
namespace {

std::string status_of(Rig& rig, double t) {
  const auto l = rig.send("?", t);
  return l.empty() ? "" : l.front();
}

// protocol.c, protocol_exec_rt_system(): EXEC_FEED_HOLD in STATE_IDLE sets STATE_HOLD with
// SUSPEND_HOLD_COMPLETE, so the next report says Hold:0; cycle start returns to Idle.
TEST(GrblDeviceFidelity, FeedHoldWhileIdleReportsHold0UntilCycleStart) {
  Rig rig;
  EXPECT_EQ(status_of(rig, 0).rfind("<Idle|", 0), 0u);
  rig.send("!", 0.1);
  EXPECT_EQ(status_of(rig, 0.2).rfind("<Hold:0|", 0), 0u);
  EXPECT_EQ(status_of(rig, 0.3).rfind("<Hold:0|", 0), 0u);
  rig.send("~", 0.4);
  EXPECT_EQ(status_of(rig, 0.5).rfind("<Idle|", 0), 0u);
}

// report.c: $10 bit 0 picks MPos (1) or WPos (0); bit 1 adds Bf:<free blocks>,<free RX bytes>.
// WCO: comes on the first report and then every 10th while idle; Ov: on the report after it.
TEST(GrblDeviceFidelity, StatusFieldsFollowDollar10AndRefreshCounters) {
  Rig rig;
  std::vector<std::string> reports;
  for (int i = 0; i < 21; ++i) reports.push_back(status_of(rig, 0.01 * i));
  EXPECT_NE(reports[0].find("|MPos:"), std::string::npos) << reports[0];
  EXPECT_EQ(reports[0].find("|Bf:"), std::string::npos) << "$10=1: no buffer state";
  int wco = 0, ov = 0;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const bool has_wco = reports[i].find("|WCO:") != std::string::npos;
    const bool has_ov = reports[i].find("|Ov:") != std::string::npos;
    wco += has_wco;
    ov += has_ov;
    EXPECT_EQ(has_wco, i % 10 == 0) << i << ": " << reports[i];
    EXPECT_EQ(has_ov, i % 10 == 1) << i << ": " << reports[i];
  }
  EXPECT_EQ(wco, 3);
  EXPECT_EQ(ov, 2);
  EXPECT_EQ(rig.send("$10=2\n", 1), std::vector<std::string>{"ok"});
  const std::string wpos = status_of(rig, 1.1);
  EXPECT_NE(wpos.find("|WPos:"), std::string::npos) << wpos;
  EXPECT_NE(wpos.find("|Bf:15,128"), std::string::npos) << wpos;
  rig.send("G0 X10\n", 1.2);  // instant motion: done at once, planner empty again
  EXPECT_NE(status_of(rig, 1.3).find("|Bf:15,128"), std::string::npos);
}

// settings.c: $n=value is stored (integers truncated where GRBL stores integers), listed by
// $$, rejected with error:3 for an unknown number and error:4 for a negative value.
TEST(GrblDeviceFidelity, SettingsAreStoredListedAndChecked) {
  Rig rig;
  EXPECT_EQ(rig.send("$110=1234.5\n"), std::vector<std::string>{"ok"});
  EXPECT_EQ(rig.send("$10=3.7\n"), std::vector<std::string>{"ok"});
  EXPECT_EQ(rig.send("$99=1\n"), std::vector<std::string>{"error:3"});
  EXPECT_EQ(rig.send("$120=-5\n"), std::vector<std::string>{"error:4"});
  EXPECT_EQ(rig.send("$120=abc\n"), std::vector<std::string>{"error:2"});
  const auto listing = rig.send("$$\n");
  EXPECT_NE(std::find(listing.begin(), listing.end(), "$110=1234.5"), listing.end());
  EXPECT_NE(std::find(listing.begin(), listing.end(), "$10=3"), listing.end());
  EXPECT_NE(std::find(listing.begin(), listing.end(), "$120=500"), listing.end());
}

// Real-time motion time of one 100 mm rapid after the given settings (s of simulated time,
// found by polling every 10 ms until Idle).
double rapid_seconds(const std::vector<std::string>& settings) {
  MachineProfile m = grbl_machine();
  m.travel_feed = 6000;
  Rig rig({}, 1.0, m);
  for (const std::string& s : settings)
    EXPECT_EQ(rig.send(s + "\n"), std::vector<std::string>{"ok"});
  rig.send("G0 X100\n", 0);
  for (int i = 1; i < 10000; ++i) {
    const double t = 0.01 * i;
    if (status_of(rig, t).rfind("<Idle|", 0) == 0) return t;
  }
  return -1;
}

// $110/$111 cap the rapid rate and $120/$121 the acceleration of the motion model.
TEST(GrblDeviceFidelity, MaxRateAndAccelerationSettingsDriveTheMotionModel) {
  const double base = rapid_seconds({});  // 100 mm/s, 500 mm/s^2: about 1.2 s
  const double slow_rate = rapid_seconds({"$110=600", "$111=600"});  // 10 mm/s: >= 10 s
  const double slow_accel = rapid_seconds({"$120=20", "$121=20"});   // 2 * sqrt(100 / 20) s
  EXPECT_GT(base, 1.0);
  EXPECT_LT(base, 1.5);
  EXPECT_GT(slow_rate, 10.0);
  EXPECT_LT(slow_rate, 11.0);
  EXPECT_GT(slow_accel, 4.3);
  EXPECT_LT(slow_accel, 4.7);
}

// --lose-byte-at: the N-th byte bound for the RX buffer vanishes; realtime bytes do not count.
TEST(GrblDeviceFidelity, LoseByteAtDropsExactlyThatByte) {
  Rig rig(Faults{.lose_byte_at = 7});
  rig.send("?");  // realtime: not counted
  // Bytes 1-6 "G0 X1\n", byte 7 is the 'G' of the second line: "0 X2" is an error.
  EXPECT_EQ(rig.send("G0 X1\n"), std::vector<std::string>{"ok"});
  const auto second = rig.send("G0 X2\n");
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].rfind("error:", 0), 0u) << second[0];
  EXPECT_EQ(rig.device->stats().bytes_dropped, 1);
  EXPECT_EQ(rig.send("G0 X3\n"), std::vector<std::string>{"ok"});
}

}  // namespace
}  // namespace burin::sim
