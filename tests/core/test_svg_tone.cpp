// An <image> in a hatching layer is the layer's tone target (docs/tone.md, docs/inkscape.md):
// embedded as a data: URI or linked beside the SVG, placed on the image's own rectangle.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "burin/base/error.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/core/svg_import.hpp"
#include "burin/core/tone_target.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = unsigned(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= unsigned(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= unsigned(static_cast<unsigned char>(bytes[i + 2]));
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[v & 63] : '=';
  }
  return out;
}

// Left half white, right half black, 8 x 4 pixels, as PNG bytes (and the file it was written to).
std::string half_png(const std::string& path) {
  GreyImage g{8, 4, {}};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) g.darkness.push_back(x < 4 ? 0 : 1);
  save_grey_png(path, g);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string svg_with(const std::string& image) {
  return R"(<?xml version="1.0"?><svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="100mm" height="100mm" viewBox="0 0 100 100"><g inkscape:groupmode="layer" id="layer1" inkscape:label="photo">)" +
         image + "</g></svg>";
}

void expect_half_toned(const Scene& scene) {
  ASSERT_GE(scene.shapes.size(), 1u);
  const HatchingShape& s = scene.shapes.front();
  // The mask is the image's rectangle (x 20..80, y 10..50).
  EXPECT_NEAR(s.bbox.x0, 20, 1e-6);
  EXPECT_NEAR(s.bbox.x1, 80, 1e-6);
  EXPECT_NEAR(s.bbox.y1, 50, 1e-6);
  for (int r = 0; r < s.rows; ++r) {
    EXPECT_LE(s.width.at(0, r), 0) << "white half draws nothing";
    EXPECT_GT(s.width.at(s.cols - 1, r), 0) << "black half draws";
  }
}

TEST(SvgTone, EmbeddedImageIsTheLayersToneTarget) {
  const std::string png = (std::filesystem::temp_directory_path() / "burin-svg-tone.png").string();
  const std::string uri = "data:image/png;base64," + base64(half_png(png));
  const Scene scene = parse_svg_scene(
      svg_with(R"(<image id="pic" x="20" y="10" width="60" height="40" xlink:href=")" + uri +
               "\"/>"),
      "t.svg");
  expect_half_toned(scene);
  std::filesystem::remove(png);
}

TEST(SvgTone, LinkedImageIsFoundBesideTheSvg) {
  const auto dir = std::filesystem::temp_directory_path() / "burin-svg-tone-dir";
  std::filesystem::create_directories(dir);
  half_png((dir / "half.png").string());
  const std::string svg = (dir / "drawing.svg").string();
  {
    std::ofstream out(svg);
    out << svg_with(R"(<image id="pic" x="20" y="10" width="60" height="40" href="half.png"/>)");
  }
  expect_half_toned(import_svg_scene(svg));
  std::filesystem::remove_all(dir);
}

TEST(SvgTone, RotatedOrSecondImagesAreErrorsNamingTheElement) {
  auto message = [](const std::string& body) {
    try {
      parse_svg_scene(svg_with(body), "t.svg");
    } catch (const InputError& e) {
      return std::string(e.what()) + " @ " + e.place();
    }
    return std::string();
  };
  const std::string img = R"(x="0" y="0" width="10" height="10" href="a.png")";
  EXPECT_NE(message("<image id=\"tilted\" transform=\"rotate(30)\" " + img + "/>").find("tilted"),
            std::string::npos);
  EXPECT_NE(message("<image id=\"one\" " + img + "/><image id=\"two\" " + img + "/>").find("two"),
            std::string::npos);
  EXPECT_NE(message("<image id=\"missing\" " + img + "/>").find("a.png"), std::string::npos);
}

}  // namespace
}  // namespace burin
