// burin gcode | hpgl | svg | stats, run as a subprocess.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_support.hpp"

namespace burin::output_cli_test {
namespace {

using Outcome = test::CliRun;
using test::read_file;

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("burin-output-cli-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

// `cd DIR && burin ARGS`, capturing both streams.
Outcome burin(const std::string& args, const std::string& dir = BURIN_SOURCE_DIR) {
  return test::run_burin(args, "cd '" + dir + "' && ");
}

const std::string kScene = std::string(BURIN_SOURCE_DIR) + "/configs/scenes/default.json";

TEST(OutputCli, GcodeFromTheRepoRootAndFromElsewhereIsTheSame) {
  const std::string a = temp("a.gcode"), b = temp("b.gcode");
  const Outcome r1 =
      burin("gcode configs/scenes/default.json -o " + a + " --machine generic-grbl-servo -q");
  ASSERT_EQ(r1.code, 0) << r1.err;
  const Outcome r2 = burin("gcode " + kScene + " -o " + b + " --machine generic-grbl-servo -q",
                           std::filesystem::temp_directory_path().string());
  ASSERT_EQ(r2.code, 0) << r2.err;
  const std::string text = read_file(a);
  EXPECT_EQ(text, read_file(b));  // deterministic, and the profile was found from /tmp too
  EXPECT_NE(text.find("\nG21\nG90\n"), std::string::npos);
  std::istringstream lines(text);
  std::string line;
  std::size_t count = 0;
  while (std::getline(lines, line)) {
    EXPECT_LE(line.size(), 80u) << line;
    ++count;
  }
  EXPECT_GT(count, 100u);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(OutputCli, BadProfileNamesTheKeyAndLeavesNoOutput) {
  const std::string profile = temp("bad.toml"), out = temp("bad.gcode");
  std::ofstream(profile) << "[machine]\nname = \"bad\"\ndraw_feed = \"12 furlong\"\n";
  const Outcome r = burin("gcode " + kScene + " -o " + out + " --machine " + profile);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("machine.draw_feed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("burin: error:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::ofstream(profile) << "[machine]\nname = \"bad\"\nspeed = 3\n";
  const Outcome r2 = burin("gcode " + kScene + " -o " + out + " --machine " + profile);
  EXPECT_NE(r2.code, 0);
  EXPECT_NE(r2.err.find("machine.speed: unknown key"), std::string::npos) << r2.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove(profile);
}

TEST(OutputCli, OversizePlotIsRefusedAndAnOldFileSurvives) {
  const std::string out = temp("keep.gcode");
  std::ofstream(out) << "keep\n";
  const Outcome r = burin("gcode configs/scenes/illustration-a3.json -o " + out + " -q");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("exceeds paper A4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" mm along "), std::string::npos) << r.err;
  EXPECT_EQ(read_file(out), "keep\n");
  std::filesystem::remove(out);
}

TEST(OutputCli, HpglSvgAndStats) {
  const std::string hpgl = temp("o.hpgl"), svg = temp("o.svg");
  Outcome r = burin("hpgl configs/scenes/default.json -o " + hpgl + " -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string h = read_file(hpgl);
  EXPECT_EQ(h.rfind("IN;\nSP1;\nVS38;\n", 0), 0u);
  EXPECT_NE(h.find("\nPU;SP0;\n"), std::string::npos);
  r = burin("svg configs/scenes/default.json -o " + svg + " -q --machine hp7475a");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(read_file(svg).find("inkscape:groupmode=\"layer\" inkscape:label=\"pen 1\""),
            std::string::npos);
  r = burin("stats configs/scenes/default.json -q");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* field :
       {"pen-down length", "pen-up travel", "pen lifts", "estimated time", "bytes"})
    EXPECT_NE(r.out.find(field), std::string::npos) << field << "\n" << r.out;
  r = burin("hpgl configs/scenes/default.json -o " + hpgl + " --machine generic-grbl-servo -q");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("grbl"), std::string::npos) << r.err;
  std::filesystem::remove(hpgl);
  std::filesystem::remove(svg);
}

TEST(OutputCli, OptionsAreChecked) {
  const std::string out = temp("x.gcode");
  Outcome r = burin("gcode configs/scenes/default.json -o " + out + " --passes many");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("--passes"), std::string::npos) << r.err;
  r = burin("gcode configs/scenes/default.json -o " + out + " --paper B11");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("paper \"B11\""), std::string::npos) << r.err;
  r = burin("gcode configs/scenes/default.json -o " + out + " --machine no-such-machine");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("looked in"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // Fixed passes and ordering off still give a valid file.
  r = burin("gcode configs/scenes/default.json -o " + out + " --passes 1 --no-optimize -q");
  EXPECT_EQ(r.code, 0) << r.err;
  std::filesystem::remove(out);
}

TEST(OutputCli, EveryCommandHasHelpWithExamples) {
  for (const char* cmd : {"gcode", "hpgl", "svg", "stats"}) {
    const Outcome r = burin(std::string(cmd) + " --help");
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.out.find("Examples:"), std::string::npos) << cmd;
    EXPECT_NE(r.out.find("--machine"), std::string::npos) << cmd;
  }
}

// The ordering's saving shows: the greedy nearest-neighbour baseline beside the result, the
// result never above it, and no baseline line when ordering is off.
TEST(OutputCli, StatsShowTheGreedyBaseline) {
  Outcome r =
      burin("stats configs/scenes/illustration-a3.json --machine grbl-z-axis --paper A3 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto number_after = [&](const std::string& label) {
    const std::size_t at = r.out.find(label);
    EXPECT_NE(at, std::string::npos) << label << "\n" << r.out;
    return at == std::string::npos ? -1.0 : std::stod(r.out.substr(at + label.size()));
  };
  const double travel = number_after("pen-up travel"), greedy = number_after("greedy baseline");
  EXPECT_GT(greedy, 0);
  EXPECT_LE(travel, greedy) << r.out;
  r = burin("stats configs/scenes/default.json --no-optimize -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("greedy baseline"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace burin::output_cli_test
