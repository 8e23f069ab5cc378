// `burin plot` and `burin ports` as a user runs them: help, dry run, output file, bad options,
// missing devices, resume errors. (Streaming itself: tests/plotter/test_plot_e2e.cpp.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_support.hpp"

namespace {

namespace test = burin::test;

namespace fs = std::filesystem;

const std::string kScene = std::string(BURIN_SOURCE_DIR) + "/configs/scenes/default.json";

using Result = test::CliRun;
using test::read_file;

class PlotCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("burin-plot-cli-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return dir_ + "/" + name; }

  // Runs burin with a time limit (coreutils timeout), stdin from /dev/null.
  Result burin(const std::string& args) const { return test::run_burin(args, "timeout 60 "); }
  std::string dir_;
};

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_F(PlotCli, HelpHasExamplesAndDocumentsKeysAndSignals) {
  const Result r = burin("plot --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(has(r.out, "Examples:"));
  EXPECT_TRUE(has(r.out, "burin plot configs/scenes/default.json"));
  EXPECT_TRUE(has(r.out, "--resume"));
  EXPECT_TRUE(has(r.out, "SIGUSR1"));
  const Result p = burin("ports --help");
  EXPECT_EQ(p.code, 0);
  EXPECT_TRUE(has(p.out, "Examples:"));
}

TEST_F(PlotCli, DryRunEstimatesAndWritesNothing) {
  const Result r = burin("plot " + kScene + " --dry-run -q --journal " + file("j") + " -o " +
                         file("job.gcode") + " --preview " + file("p.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "dry run:"));
  EXPECT_TRUE(has(r.out, "estimated plot time"));
  EXPECT_TRUE(has(r.out, "lines"));
  EXPECT_FALSE(fs::exists(file("job.gcode")));
  EXPECT_FALSE(fs::exists(file("j")));
  EXPECT_FALSE(fs::exists(file("p.png")));
}

TEST_F(PlotCli, OutputKeepsTheJobAndTheJournalSaysComplete) {
  const Result r =
      burin("plot " + kScene + " -q -o " + file("job.gcode") + " --preview " + file("p.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string job = read_file(file("job.gcode"));
  EXPECT_TRUE(has(job, "G21\nG90\n"));
  EXPECT_TRUE(fs::file_size(file("p.png")) > 1000);
  const std::string journal = read_file(file("job.gcode.journal"));
  EXPECT_EQ(journal.rfind("burin-journal 1\n", 0), 0u);
  EXPECT_TRUE(has(journal, "\nend complete "));
  // Resuming a complete job sends nothing and says so.
  const Result again =
      burin("plot " + kScene + " -o " + file("job.gcode") + " --resume --preview " + file("q.png"));
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(has(again.err, "nothing to resume")) << again.err;
  EXPECT_FALSE(fs::exists(file("q.png")));
}

TEST_F(PlotCli, BadProtocolIsAUsageMessage) {
  const Result r = burin("plot " + kScene + " --protocol fast -q");
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "--protocol")) << r.err;
  EXPECT_TRUE(has(r.err, "counting or simple")) << r.err;
}

// An unknown paper is refused before the scene is hatched or planned (no progress output) and
// leaves no preview behind.
TEST_F(PlotCli, UnknownPaperIsRefusedBeforeAnyWork) {
  const Result r = burin("plot " + kScene + " --paper A0-sideways --preview " + file("p.png"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("paper \"A0-sideways\": unknown paper size"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("marks"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file("p.png")));
}

TEST_F(PlotCli, MissingDeviceIsALinkFailureNamingIt) {
  const Result r = burin("plot " + kScene + " -q --port /dev/ttyUSB-burin-none");
  EXPECT_EQ(r.code, 3);
  EXPECT_TRUE(has(r.err, "/dev/ttyUSB-burin-none")) << r.err;
  EXPECT_TRUE(has(r.err, "no such serial device")) << r.err;
}

TEST_F(PlotCli, ResumeWithoutJournalOrForAnotherJobIsRefused) {
  Result r = burin("plot " + kScene + " -q --resume --journal " + file("none.journal"));
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "no job journal")) << r.err;
  std::ofstream(file("other.journal")) << "burin-journal 1\njob x lines 3 hash 0123\nstart 0\n";
  r = burin("plot " + kScene + " -q --resume --journal " + file("other.journal"));
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "different job")) << r.err;
}

TEST_F(PlotCli, PortsListsWithoutFailing) {
  const Result r = burin("ports");
  EXPECT_EQ(r.code, 0) << r.err;
  for (std::istringstream lines(r.out); !lines.eof();) {
    std::string line;
    std::getline(lines, line);
    if (!line.empty() && line[0] != ' ') {
      EXPECT_EQ(line.rfind("/dev/", 0), 0u) << line;
    }
  }
}
