// burin hatch and burin import as a user runs them: the real executable in a subprocess.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "burin/core/scene_io.hpp"
#include "cli_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::run_burin;

const std::string kData = BURIN_SOURCE_DIR "/tests/data";

class HatchCli : public test::TempDirTest {
 protected:
  HatchCli() : TempDirTest("burin-hatch-cli-") {}
  std::size_t files_in_dir() const {
    return std::size_t(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
};

TEST_F(HatchCli, HelpHasExamples) {
  for (const char* cmd : {"hatch --help", "import --help"}) {
    const CliRun r = run_burin(cmd);
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.out.find("Examples:"), std::string::npos) << r.out;
  }
  EXPECT_NE(run_burin("hatch --help").out.find("--seeding"), std::string::npos);
}

TEST_F(HatchCli, SceneToMarksJsonInsideTheMask) {
  const CliRun r =
      run_burin("hatch " + kData + "/scenes/square.json -o " + out("m.json") + " --stats -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::read_file(out("m.json")));
  EXPECT_EQ(j["burin"], 1);
  ASSERT_TRUE(j["marks"].is_array());
  ASSERT_GT(j["marks"].size(), 10u);
  std::size_t points = 0;
  for (const auto& m : j["marks"]) {
    EXPECT_EQ(m["shape"], "square");
    for (const auto& p : m["points"]) {
      ASSERT_EQ(p.size(), 3u);
      EXPECT_GE(p[0].get<double>(), 10 - 0.05);  // the mask is [10, 110]^2
      EXPECT_LE(p[0].get<double>(), 110 + 0.05);
      EXPECT_GE(p[1].get<double>(), 10 - 0.05);
      EXPECT_LE(p[1].get<double>(), 110 + 0.05);
      EXPECT_GE(p[2].get<double>(), 0);
      EXPECT_LE(p[2].get<double>(), 0.5 + 1e-9);  // width field x taper
      ++points;
    }
  }
  // --stats reports what was written.
  EXPECT_NE(r.out.find("marks: " + std::to_string(j["marks"].size()) + "\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("points: " + std::to_string(points) + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("arena bytes: "), std::string::npos);
  EXPECT_NE(r.out.find(" ms"), std::string::npos);
}

TEST_F(HatchCli, SameSceneSameBytes) {
  for (const char* seeding : {"grid", "line", "neighbour"}) {
    const std::string args =
        "hatch " + kData + "/scenes/square.json -q --seeding " + seeding + " -o ";
    ASSERT_EQ(run_burin(args + out("a.json")).code, 0) << seeding;
    ASSERT_EQ(run_burin(args + out("b.json")).code, 0) << seeding;
    EXPECT_EQ(test::read_file(out("a.json")), test::read_file(out("b.json"))) << seeding;
  }
}

TEST_F(HatchCli, SvgOutputWithMaskOutlines) {
  const CliRun r =
      run_burin("hatch " + kData + "/scenes/square.json -q --show-mask -o " + out("m.svg"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string svg = test::read_file(out("m.svg"));
  EXPECT_NE(svg.find("width=\"120mm\" height=\"120mm\" viewBox=\"0 0 120 120\""),
            std::string::npos);
  EXPECT_NE(svg.find("<g id=\"masks\""), std::string::npos);
  EXPECT_NE(svg.find("<g id=\"marks\""), std::string::npos);
  EXPECT_NE(svg.find("<path fill="), std::string::npos);  // at least one mark outline
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST_F(HatchCli, InkscapeDrawingIsAScene) {
  const CliRun r = run_burin("hatch " + kData + "/inkscape/torso.svg -q -o " + out("m.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::read_file(out("m.json")));
  std::set<std::string> shapes;
  for (const auto& m : j["marks"]) shapes.insert(m["shape"].get<std::string>());
  EXPECT_EQ(shapes, (std::set<std::string>{"torso", "background", "cloth"}));
}

TEST_F(HatchCli, BadScenesGiveOneMessageAndNoOutput) {
  struct Case {
    const char* file;
    const char* place;
  } cases[] = {
      {"bad-unknown-key.json", ": /shapes/0/spacng: unknown key (expected one of: "},
      {"bad-self-intersecting.json", ": /shapes/0/mask/0: mask curve crosses itself at ("},
      {"bad-syntax.json", ": line 6, column 11: invalid JSON"},
      {"bad-overflow.json", ": /shapes/0/spacing: expected a finite number"},
      {"bad-grid-count.json", ": /shapes/0/width/values: expected cols x rows = 4 entries"},
      {"bad-too-fine.json", ": /shapes/0/spacing: spacing 0.1 mm"}};
  std::ofstream(out("m.json")) << "previous";
  for (const Case& c : cases) {
    const std::string scene = kData + "/scenes/" + c.file;
    for (const char* output : {"m.json", "new.svg"}) {
      const CliRun r = run_burin("hatch " + scene + " -o " + out(output));
      EXPECT_NE(r.code, 0) << c.file;
      EXPECT_EQ(r.err.rfind("burin: error: " + scene + c.place, 0), 0u) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one message
    }
  }
  EXPECT_EQ(test::read_file(out("m.json")), "previous");  // untouched
  EXPECT_FALSE(fs::exists(out("new.svg")));
  EXPECT_EQ(files_in_dir(), 1u);  // no temporary left behind
}

TEST_F(HatchCli, UsageErrors) {
  EXPECT_NE(run_burin("hatch " + kData + "/scenes/square.json -o " + out("m.png")).code, 0);
  EXPECT_NE(run_burin("hatch " + kData + "/scenes/square.json").code, 0);
  EXPECT_NE(
      run_burin("hatch " + kData + "/scenes/square.json -o " + out("m.json") + " --seeding best")
          .code,
      0);
  EXPECT_NE(
      run_burin("hatch " + kData + "/scenes/square.json -o " + out("m.json") + " --step -1").code,
      0);
  const CliRun missing = run_burin("hatch /nonexistent/scene.json -o " + out("m.json"));
  EXPECT_NE(missing.code, 0);
  EXPECT_NE(missing.err.find("/nonexistent/scene.json"), std::string::npos);
  EXPECT_EQ(files_in_dir(), 0u);
}

TEST_F(HatchCli, ProgressGoesToStderrAsPlainLinesWhenPiped) {
  const CliRun r = run_burin("hatch " + kData + "/scenes/square.json -o " + out("m.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("progress: 100% 1/1 shapes"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);  // no bar redraws into a pipe
  EXPECT_EQ(r.out, "");                            // stdout stays clean without --stats
}

TEST_F(HatchCli, StepOverrideIsBounded) {
  const CliRun tiny =
      run_burin("hatch " + kData + "/scenes/square.json -o " + out("m.json") + " --step 0.001");
  EXPECT_NE(tiny.code, 0);
  EXPECT_NE(tiny.err.find("--step: expected at least 0.01 mm"), std::string::npos) << tiny.err;
  EXPECT_FALSE(fs::exists(out("m.json")));
  const CliRun fine = run_burin("hatch " + kData + "/scenes/square.json -q -o " + out("m.json") +
                                " --step 0.5 --stats");
  EXPECT_EQ(fine.code, 0) << fine.err;
}

TEST_F(HatchCli, ImportWritesASceneThatLoadsLikeTheDrawing) {
  const CliRun r = run_burin("import " + kData + "/inkscape/torso.svg -o " + out("scene.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const Scene from_json = load_scene(out("scene.json"));
  const Scene from_svg = load_scene(kData + "/inkscape/torso.svg");
  ASSERT_EQ(from_json.shapes.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(from_json.shapes[i].name, from_svg.shapes[i].name);
    EXPECT_EQ(from_json.shapes[i].mask, from_svg.shapes[i].mask);
    EXPECT_EQ(from_json.shapes[i].cols, from_svg.shapes[i].cols);
  }
  // Point lists stay on one line each, so the file is readable.
  const std::string text = test::read_file(out("scene.json"));
  EXPECT_NE(text.find("[[100, 100], ["), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(run_burin("import " + kData + "/inkscape/torso.svg -o -").out.find("\"burin\": 1"),
            std::string::npos);
}

// The Inkscape extension's "burin marks" layer (inkscape/burin_hatch.py) is burin's output: it
// holds unmarked paths and an attribute no shape may have, so reading it as a shape would fail.
TEST_F(HatchCli, ImportIgnoresTheMarksLayer) {
  std::string svg = test::read_file(kData + "/inkscape/torso.svg");
  svg.insert(
      svg.rfind("</svg>"),
      "<g inkscape:groupmode=\"layer\" id=\"burin-marks\" inkscape:label=\"burin marks\" "
      "data-burin-role=\"marks\" sodipodi:insensitive=\"true\"><g data-burin-source=\"layer1\">"
      "<path id=\"path9\" style=\"fill:#000000\" d=\"M 1,1 2,1 2,2 Z\"/></g></g>\n");
  { std::ofstream(out("hatched.svg")) << svg; }
  const CliRun with_marks = run_burin("import " + out("hatched.svg") + " -o -");
  ASSERT_EQ(with_marks.code, 0) << with_marks.err;
  const CliRun without = run_burin("import " + kData + "/inkscape/torso.svg -o -");
  EXPECT_EQ(with_marks.out, without.out);
  // The same layer without its role is read, and refused, as a shape.
  svg.replace(svg.find("data-burin-role=\"marks\""), 23, "");
  { std::ofstream(out("plain.svg")) << svg; }
  const CliRun plain = run_burin("import " + out("plain.svg") + " -o -");
  EXPECT_NE(plain.code, 0);
  EXPECT_NE(plain.err.find("path9"), std::string::npos) << plain.err;
}

TEST_F(HatchCli, ImportOfABadDrawingNamesTheElementAndWritesNothing) {
  const CliRun r =
      run_burin("import " + kData + "/inkscape/bad-unmarked.svg -o " + out("scene.json"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("bad-unmarked.svg: element \"path123\": not marked as mask"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(files_in_dir(), 0u);
}

// A shape whose arena the system refuses (here an address-space limit of 400 MB against the
// 870 MiB a 1 m square at spacing 1 and step 0.2 needs) is one clear message naming that shape
// by its place in the scene, and no output.
TEST_F(HatchCli, RefusedEngineMemoryNamesTheShapeAndTheSize) {
  const std::string scene = out("big.json");
  std::ofstream(scene) << R"({"burin": 1, "canvas": {"width": 1000, "height": 1000}, "shapes": [
      {"name": "small", "mask": [[[0, 0], [10, 0], [10, 10], [0, 10]]],
       "width": 0.5, "spacing": 1.0, "direction": 30},
      {"name": "big", "mask": [[[0, 0], [1000, 0], [1000, 1000], [0, 1000]]],
       "width": 0.5, "spacing": 1.0, "direction": 30, "step": 0.2}]})";
  const CliRun r = run_burin("hatch " + scene + " -o " + out("marks.json"), "ulimit -v 400000; ");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("shape 1 (\"big\"): could not reserve"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("MiB for the engine"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out("marks.json")));
}

}  // namespace
}  // namespace burin
