// burin watch as a user runs it: a child process redrawing its preview as the scene is saved,
// including a half-written save (error shown, last good preview kept, next save picked up).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "child_support.hpp"
#include "cli_support.hpp"

namespace burin {
namespace {

namespace fs = std::filesystem;
using test::Child;
using test::read_file;
using test::run_burin;

constexpr int kUpdateWaitMs = 60'000;  // a loaded CI machine; an update takes well under 1 s

class WatchCli : public test::TempDirTest {
 protected:
  WatchCli() : TempDirTest("burin-watch-cli-") {}
  static void save(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;  // closed here: IN_CLOSE_WRITE
  }
};

const std::regex kDone(
    R"(update (\d+): ([0-9.]+) ms \(cpu [0-9.]+ ms\), (\d+) marks, \d+ pen paths -> .*)");

TEST_F(WatchCli, HelpHasExamples) {
  const test::CliRun r = run_burin("watch --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("Examples:"), std::string::npos) << r.out;
}

TEST_F(WatchCli, HalfWrittenSaveKeepsTheLastGoodPreviewUntilTheNextSave) {
  const std::string scene = out("scene.json"), png = out("preview.png"), err = out("err.txt");
  const std::string good = read_file(BURIN_SOURCE_DIR "/configs/scenes/default.json");
  save(scene, good);
  Child child;
  test::spawn(child, {"watch", scene, "-o", png, "--count", "3", "-q"}, err);

  std::smatch m;
  std::string line = child.first_line(kUpdateWaitMs);
  ASSERT_TRUE(std::regex_match(line, m, kDone)) << line << read_file(err);
  EXPECT_EQ(m[1], "1");
  EXPECT_GT(std::stoi(m[3]), 30);  // default.json hatches into 66 marks
  const std::string first_png = read_file(png);
  ASSERT_EQ(first_png.substr(1, 3), "PNG");

  save(scene, good.substr(0, good.size() / 2));  // the editor was interrupted mid-write
  line = child.first_line(kUpdateWaitMs);
  EXPECT_EQ(line, "update 2: failed, preview kept");
  const std::string message = read_file(err);
  EXPECT_NE(message.find("burin watch: error: " + scene), std::string::npos) << message;
  EXPECT_EQ(read_file(png), first_png);
  std::size_t files = 0;  // nothing half-written left beside the preview
  for ([[maybe_unused]] const auto& f : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 3u);  // scene.json, preview.png, err.txt

  // The next save, atomically as many editors do (a new file renamed over the old one).
  save(out("scene.json.new"), read_file(BURIN_SOURCE_DIR "/tests/data/scenes/square.json"));
  fs::rename(out("scene.json.new"), scene);
  line = child.first_line(kUpdateWaitMs);
  ASSERT_TRUE(std::regex_match(line, m, kDone)) << line << read_file(err);
  EXPECT_EQ(m[1], "3");
  EXPECT_NE(read_file(png), first_png);
  EXPECT_EQ(child.wait_exit(kUpdateWaitMs), 0);  // --count 3 reached
}

TEST_F(WatchCli, SvgDrawingToSvgPreviewAndIdleExit) {
  const std::string svg = out("preview.svg");
  Child child;
  test::spawn(child, {"watch", BURIN_SOURCE_DIR "/tests/data/inkscape/torso.svg", "-o", svg,
                      "--idle-exit", "0.2", "-q"});
  const std::string line = child.first_line(kUpdateWaitMs);
  EXPECT_TRUE(std::regex_match(line, kDone)) << line;
  EXPECT_EQ(child.wait_exit(kUpdateWaitMs), 0);  // nobody saved within 0.2 s
  const std::string text = read_file(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("<path"), std::string::npos);
}

TEST_F(WatchCli, BadArgumentsFailBeforeWatching) {
  const std::string scene = BURIN_SOURCE_DIR "/tests/data/scenes/square.json";
  test::CliRun r = run_burin("watch " + scene + " -o " + out("p.gif"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("preview must end in .png or .svg"), std::string::npos) << r.err;
  r = run_burin("watch " + out("missing/scene.json") + " -o " + out("p.png"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace burin
