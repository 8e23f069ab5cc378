// burin sim and burin preview as a user runs them: a child process, its pty, its files.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "child_support.hpp"
#include "sim/pty_host.hpp"

namespace {

using namespace std::chrono_literals;
using burin::test::Child;
using burin::test::spawn;

std::string machine_path(const std::string& name) {
  return std::string(BURIN_SOURCE_DIR) + "/configs/machines/" + name + ".toml";
}

int run(const std::string& command) {
  return std::system((command + " 2>/dev/null").c_str());
}

std::vector<std::string> log_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && l[0] != '#') lines.push_back(l);
  return lines;
}

TEST(SimCli, RunsUntilSigtermThenWritesPictureAndMoveLog) {
  const std::string dir = ::testing::TempDir();
  const std::string png = dir + "cli_sim.png", log = dir + "cli_sim.log", link = dir + "cli_link";
  std::remove(png.c_str());
  Child child;
  spawn(child, {"sim", "--machine", machine_path("generic-grbl-servo"), "--speed", "0", "--png",
                png, "--log", log, "--link", link, "-q"});
  const std::string device = child.first_line(5000);
  ASSERT_EQ(device.rfind("/dev/pts/", 0), 0u) << device;
  burin::sim::test::PtyHost host(link);  // the symlink leads to the same device
  EXPECT_EQ(host.read_line(3000), "Grbl 1.1h ['$' for help]");
  const char* job[] = {"G21",        "G90", "G0 X10 Y10", "M3 S1000", "G1 X50 Y10 F3000",
                       "G1 X50 Y40", "M5",  "G0 X0 Y0"};
  for (const char* line : job) {
    host.write_all(std::string(line) + "\n");
    ASSERT_EQ(host.read_line(3000), "ok") << line;
  }
  ASSERT_EQ(::kill(child.pid, SIGTERM), 0);
  EXPECT_EQ(child.wait_exit(10000), 0);
  const auto lines = log_lines(log);
  ASSERT_EQ(lines.size(), 5u);  // travel, touch dot, two strokes, travel home
  EXPECT_EQ(lines[2], "5 D 10.000 10.000 50.000 10.000");
  EXPECT_EQ(lines[3], "6 D 50.000 10.000 50.000 40.000");
  std::ifstream picture(png, std::ios::binary);
  EXPECT_TRUE(picture.good());
  EXPECT_NE(::access(link.c_str(), F_OK), 0) << "the link is removed on exit";
}

TEST(SimCli, ExitAfterIdleEndsByItself) {
  Child child;
  spawn(child, {"sim", "--machine", machine_path("hp7475a"), "--exit-after-idle", "0.5", "-q"});
  EXPECT_EQ(child.first_line(5000).rfind("/dev/pts/", 0), 0u);
  EXPECT_EQ(child.wait_exit(10000), 0);
}

TEST(PreviewCli, GcodeFileBecomesAPictureAndBadInputLeavesNone) {
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "good.gcode", bad = dir + "bad.gcode";
  std::ofstream(good) << "G21\nG90\nG0 X20 Y20\nM3 S1000\nG2 X40 Y20 I10 J0 F2000\nM5\n";
  std::ofstream(bad) << "G21\nG1 X10 Y10 F100\nG54\n";
  const std::string out = dir + "preview.png", svg = dir + "preview.svg";
  std::remove(out.c_str());
  ASSERT_EQ(run(std::string(BURIN_EXE) + " preview " + good + " -o " + out + " --travel"), 0);
  std::ifstream png(out, std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  ASSERT_EQ(run(std::string(BURIN_EXE) + " preview " + good + " -o " + svg), 0);
  const std::string bad_out = dir + "bad.png";
  std::remove(bad_out.c_str());
  const std::string message_file = dir + "bad.txt";
  const int code = std::system(
      (std::string(BURIN_EXE) + " preview " + bad + " -o " + bad_out + " 2>" + message_file)
          .c_str());
  EXPECT_NE(code, 0);
  std::stringstream message;
  message << std::ifstream(message_file).rdbuf();
  EXPECT_NE(message.str().find("line 3"), std::string::npos) << message.str();
  EXPECT_NE(message.str().find("error:20"), std::string::npos) << message.str();
  EXPECT_NE(::access(bad_out.c_str(), F_OK), 0) << "no picture from bad input";
}

TEST(SimCli, HelpShowsExamples) {
  const std::string dir = ::testing::TempDir();
  for (const char* command : {"sim", "preview"}) {
    const std::string file = dir + "help.txt";
    ASSERT_EQ(std::system((std::string(BURIN_EXE) + " " + command + " --help >" + file).c_str()),
              0);
    std::stringstream text;
    text << std::ifstream(file).rdbuf();
    EXPECT_NE(text.str().find("Examples:"), std::string::npos) << command;
  }
}

}  // namespace
