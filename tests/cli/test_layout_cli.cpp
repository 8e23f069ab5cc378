// Layout options (--orientation --rotate --center --fit --scale --offset --margin --paper) on
// the real executable; HP-GL sizes read back by hp2xx, a reader burin did not write.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_support.hpp"

namespace burin::layout_cli_test {
namespace {

using test::read_file;

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("burin-layout-cli-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

test::CliRun burin(const std::string& args) {
  return test::run_burin(args, std::string("cd '") + BURIN_SOURCE_DIR + "' && ");
}

// An Inkscape-like A4-landscape page: a hatched rectangle 20..277 x 20..190 mm on 297 x 210.
std::string landscape_scene() {
  const std::string path = temp("landscape.json");
  std::ofstream(path) << R"({"burin":1,"canvas":{"width":297,"height":210},"shapes":[{"name":"r",)"
                         R"("mask":[[[20,20],[277,20],[277,190],[20,190]]],"width":0.4,)"
                         R"("spacing":5,"direction":30}]})";
  return path;
}

TEST(LayoutCli, LandscapePageOnA4IsTurnedAndTheSummarySaysSo) {
  const std::string scene = landscape_scene(), out = temp("a.gcode");
  test::CliRun r = burin("gcode " + scene + " -o " + out + " --paper A4");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("turned 90 degrees counter-clockwise to fit"), std::string::npos) << r.err;
  std::filesystem::remove(out);
  r = burin("gcode " + scene + " -o " + out + " --paper A4 --orientation portrait");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("exceeds paper A4 (210 x 297 mm) by"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("it fits turned (--orientation landscape) or scaled by 0.71 (--fit)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = burin("stats " + scene + " --machine hp7475a --paper A4 --center -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("placement        placed on A4 (210 x 297 mm): turned 90 degrees"),
            std::string::npos)
      << r.out;
  std::filesystem::remove(scene);
}

TEST(LayoutCli, BadLayoutOptionsNameTheOptionAndWriteNothing) {
  const std::string scene = landscape_scene(), out = temp("b.gcode");
  const char* cases[][2] = {
      {"--rotate 45", "--rotate"},
      {"--center middle", "--center"},
      {"--offset 5", "--offset"},
      {"--margin 1,2", "--margin"},
      {"--margin -3", "--margin"},
      {"--fit --scale 2", "--fit"},
      {"--scale 0", "--scale"},
      {"--rotate 90 --orientation portrait", "--orientation"},
      {"--margin 120", "--margin"},
      {"--paper 12x", "paper \"12x\""},
      {"--orientation sideways", "--orientation"},
  };
  for (const auto& c : cases) {
    const test::CliRun r = burin("gcode " + scene + " -o " + out + " " + c[0]);
    EXPECT_NE(r.code, 0) << c[0];
    EXPECT_NE(r.err.find(c[1]), std::string::npos) << c[0] << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c[0];
  }
  // A bare --center at the end, and the two values, are accepted.
  for (const char* ok : {"--center", "--center canvas", "--center ink", "--center --fit"}) {
    const test::CliRun r = burin("gcode " + scene + " -o " + out + " -q " + ok);
    EXPECT_EQ(r.code, 0) << ok << ": " << r.err;
  }
  std::filesystem::remove(out);
  std::filesystem::remove(scene);
}

// hp2xx -t draws the HP-GL at its true size; its EPS bounding box (points) is the drawing's
// size as an independent HP-GL reader sees it.
std::pair<double, double> hp2xx_size_mm(const std::string& hpgl) {
  const std::string eps = hpgl + ".eps";
  const std::string cmd = "hp2xx -q -m eps -t -f '" + eps + "' '" + hpgl + "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return {-1, -1};
  std::istringstream in(read_file(eps));
  std::filesystem::remove(eps);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("%%BoundingBox:", 0) == 0) {
      std::istringstream b(line.substr(14));
      double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      b >> x0 >> y0 >> x1 >> y1;
      return {(x1 - x0) * 25.4 / 72, (y1 - y0) * 25.4 / 72};
    }
  return {-1, -1};
}

TEST(LayoutCli, FitScalesTheHpglDrawingKeepingItsAspectAsHp2xxReadsIt) {
  if (std::system("command -v hp2xx >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "hp2xx not installed (scripts/install-deps.sh)";
  const std::string scene = landscape_scene(), hpgl = temp("fit.hpgl");
  // Without --fit: the ink (257 x 170 mm) at true size.
  test::CliRun r =
      burin("hpgl " + scene + " -o " + hpgl + " --machine hp7475a --paper A4-landscape -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto [w1, h1] = hp2xx_size_mm(hpgl);
  ASSERT_GT(w1, 0) << "hp2xx failed";
  // --fit with 20 mm margins: the canvas 297 x 210 into 257 x 170 scales by 170 / 210.
  r = burin("hpgl " + scene + " -o " + hpgl + " --machine hp7475a --paper A4-landscape --fit " +
            "--margin 20 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto [w2, h2] = hp2xx_size_mm(hpgl);
  const double s = 170.0 / 210.0;
  EXPECT_NEAR(w2, w1 * s, 1.0);  // hp2xx rounds to whole points and pads by the pen width
  EXPECT_NEAR(h2, h1 * s, 1.0);
  EXPECT_NEAR(w2 / h2, w1 / h1, 0.01);
  EXPECT_NEAR(w1, 257, 1.5);
  EXPECT_NEAR(h1, 170, 1.5);
  std::filesystem::remove(hpgl);
  std::filesystem::remove(scene);
}

TEST(LayoutCli, RolandRefusesTheTopLeftPageButTakesItCentred) {
  const std::string scene = temp("edge.json"), out = temp("r.hpgl");
  // Ink from 3 mm below the page's top edge: outside the DXY-1300's 276 mm window when the
  // page hangs from the A3 sheet's top-left corner.
  std::ofstream(scene) << R"({"burin":1,"canvas":{"width":297,"height":210},"shapes":[{"name":"r",)"
                          R"("mask":[[[5,3],[292,3],[292,207],[5,207]]],"width":0.4,)"
                          R"("spacing":5,"direction":0}]})";
  test::CliRun r = burin("hpgl " + scene + " -o " + out + " --machine roland-dxy1300 -q");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("along device Y"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("centred (--center)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = burin("hpgl " + scene + " -o " + out + " --machine roland-dxy1300 -q --center");
  EXPECT_EQ(r.code, 0) << r.err;
  std::filesystem::remove(out);
  std::filesystem::remove(scene);
}

// burin plot on the built-in simulator: the device's executed moves, mapped back to sheet mm by
// the simulator, show the turned drawing with its ink centred on the sheet, for both dialects.
TEST(LayoutCli, PlotOnTheSimulatorDrawsThePlacedDrawing) {
  const std::string scene = landscape_scene(), log = temp("moves.log"), png = temp("p.png");
  for (const char* machine : {"generic-grbl-servo", "hp7475a"}) {
    const test::CliRun r =
        burin("plot " + scene + " --machine " + machine + " --paper A4 --center ink -q --sim-log " +
              log + " --preview " + png + " --journal " + temp("j.journal"));
    ASSERT_EQ(r.code, 0) << machine << ": " << r.err;
    std::istringstream in(read_file(log));
    std::string line;
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream f(line);
      long source = 0;
      std::string pen;
      double a = 0, b = 0, c = 0, d = 0;
      ASSERT_TRUE(f >> source >> pen >> a >> b >> c >> d) << line;
      if (pen != "D") continue;
      x0 = std::min({x0, a, c}), x1 = std::max({x1, a, c});
      y0 = std::min({y0, b, d}), y1 = std::max({y1, b, d});
    }
    EXPECT_GE(x0, 0) << machine;
    EXPECT_LE(x1, 210) << machine;
    EXPECT_GE(y0, 0) << machine;
    EXPECT_LE(y1, 297) << machine;
    EXPECT_GT(y1 - y0, 250) << machine;  // the 257 mm side runs down the portrait sheet
    EXPECT_NEAR((x0 + x1) / 2, 105, 0.5) << machine;
    EXPECT_NEAR((y0 + y1) / 2, 148.5, 0.5) << machine;
  }
  for (const std::string& f : {scene, log, png, temp("j.journal")}) std::filesystem::remove(f);
}

}  // namespace
}  // namespace burin::layout_cli_test
