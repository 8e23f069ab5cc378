// `burin sim --machine axidraw-v3` as a user runs it: the EiBotBoard emulator on a pty in its
// own process, answering the EBB protocol, with its fault options (PRG button at T, power
// loss at T, a lost byte), and `burin plot --port` against it ending with the message that
// names the fault and the journal for --resume.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "child_support.hpp"
#include "cli_support.hpp"
#include "sim/pty_host.hpp"

namespace {

using burin::test::Child;
using burin::test::spawn;

const std::string kScene = std::string(BURIN_SOURCE_DIR) + "/configs/scenes/default.json";

TEST(EbbSimCli, AnswersTheProtocolOnItsPty) {
  const std::string link = ::testing::TempDir() + "ebb_sim_link";
  Child child;
  spawn(child, {"sim", "--machine", "axidraw-v3", "--speed", "0", "--link", link, "-q"});
  ASSERT_EQ(child.first_line(5000).rfind("/dev/pts/", 0), 0u);
  burin::sim::test::PtyHost host(link);
  host.write_all("V\r");
  EXPECT_EQ(host.read_line(3000), "EBBv13_and_above EB Firmware Version 3.0.2");
  host.write_all("SM,10,80,80\r");  // 1 mm along x, legacy reply
  EXPECT_EQ(host.read_line(3000), "OK");
  host.write_all("QS\r");
  EXPECT_EQ(host.read_line(3000), "80,80\n\rOK");  // QS: data "\n\r", then OK
  ASSERT_EQ(::kill(child.pid, SIGTERM), 0);
  EXPECT_EQ(child.wait_exit(10000), 0);
}

// burin plot --port to `burin sim` with `fault`; returns plot's exit status and stderr.
burin::test::CliRun plot_against(const std::vector<std::string>& fault, const std::string& tag) {
  const std::string dir = ::testing::TempDir() + "ebb_sim_" + tag;
  std::filesystem::create_directories(dir);
  const std::string link = dir + "/board";
  std::vector<std::string> args = {"sim", "--machine", "axidraw-v3", "--speed",
                                   "0",   "--link",    link,         "-q"};
  args.insert(args.end(), fault.begin(), fault.end());
  Child child;
  spawn(child, args);
  EXPECT_EQ(child.first_line(5000).rfind("/dev/pts/", 0), 0u);
  const burin::test::CliRun r =
      burin::test::run_burin("plot " + kScene + " --machine axidraw-v3 --port " + link +
                             " --journal " + dir + "/j --stall-timeout 3 -q");
  ::kill(child.pid, SIGTERM);
  EXPECT_EQ(child.wait_exit(10000), 0);
  return r;
}

TEST(EbbSimCli, PrgButtonAtTimeTPausesThePlot) {
  const auto r = plot_against({"--button-at", "20"}, "button");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("paused: the PRG button was pressed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
}

TEST(EbbSimCli, PowerLossAtTimeTStopsThePlot) {
  const auto r = plot_against({"--power-loss-at", "20"}, "power");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("motor power failed"), std::string::npos) << r.err;
}

TEST(EbbSimCli, LostByteIsRefusedByTheChecksum) {
  const auto r = plot_against({"--lose-byte-at", "20000"}, "byte");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("Checksum incorrect"), std::string::npos) << r.err;
}

TEST(EbbSimCli, ResetMidJobEndsThePlotWithAMessage) {
  const auto r = plot_against({"--reset-at", "400"}, "reset");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("the board reset"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("home corner by hand"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("journal:"), std::string::npos) << r.err;
}

}  // namespace
