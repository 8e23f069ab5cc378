// Tone targets on shapes (burin/core/tone_target.hpp and the "tone" op): what the fields become,
// where layers appear, the errors, the image readers and the edge-flow direction.
#include <gtest/gtest.h>

// jpeglib.h needs size_t and FILE declared before it.
#include <cstddef>
#include <cstdio>

#include <jpeglib.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "burin/base/error.hpp"
#include "burin/core/ops.hpp"
#include "burin/core/tone_target.hpp"
#include "test_ops_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using nlohmann::json;

std::vector<HatchingShape> replay(const std::string& ops, const std::string& dir = ".") {
  Scene scene;
  scene.canvas_width = 100;
  scene.canvas_height = 50;
  return replay_ops(test::grid_shape({0, 0, 100, 50}, 20, 10), json::parse(ops), scene,
                    "scene.json", "/shapes/0/ops", dir);
}

std::string error_of(const std::string& ops) {
  try {
    replay(ops);
  } catch (const InputError& e) {
    return e.place() + ": " + e.what();
  }
  return "";
}

TEST(ToneTarget, WhiteDrawsNothingAndTheModelSetsTheFields) {
  const auto white = replay(R"([{"op": "tone", "value": 0}])");
  ASSERT_EQ(white.size(), 1u);
  // No ink: at most 0 (minus a nib, so that the width crosses 0 at a cell's edge; docs/tone.md).
  for (double w : white[0].width.values) EXPECT_LE(w, 0);
  const auto grey = replay(R"([{"op": "tone", "value": 0.2, "nib": 0.3, "refine": 0}])");
  ASSERT_EQ(grey.size(), 1u);  // 0.2 needs one layer
  tone::Settings s;
  s.pen.nib = 0.3;
  for (std::size_t i = 0; i < grey[0].width.size(); ++i)
    EXPECT_NEAR(tone::coverage_of({grey[0].spacing.values[i], grey[0].width.values[i], 1}, s), 0.2,
                1e-9);
}

TEST(ToneTarget, DarkTonesAddLayersOnlyWhereNeeded) {
  // Left half white, right half black: four layers, the extra ones empty on the left.
  const auto shapes = replay(R"([{"op": "tone", "tones": [[0, 1]], "layers": 4}])");
  ASSERT_EQ(shapes.size(), 4u);
  EXPECT_EQ(shapes[1].name, "s#1");
  EXPECT_EQ(shapes[3].name, "s#3");
  for (const HatchingShape& s : shapes)
    for (int r = 0; r < s.rows; ++r) {
      EXPECT_LE(s.width.at(2, r), 0);
      EXPECT_GT(s.width.at(s.cols - 3, r), 0);
    }
  // Layer directions differ (0, 90, 45, 135 degrees from the shape's own).
  const double a0 = tensor_angle(shapes[0].direction.values[0]);
  const double a1 = tensor_angle(shapes[1].direction.values[0]);
  EXPECT_NEAR(std::abs(test::angle_diff(a0, a1)), M_PI / 2, 1e-6);
}

TEST(ToneTarget, CanvasPlacementLeavesCellsOffThePictureWhite) {
  HatchingShape s = test::grid_shape({0, 0, 100, 50}, 20, 10);
  ToneTarget t;
  t.tone = GreyImage{1, 1, {0.5}};
  t.place = {0, 0, 50, 50};  // only the left half
  const std::vector<double> tones = tone_on_grid(s, t);
  EXPECT_NEAR(tones[0], 0.5, 1e-12);
  EXPECT_EQ(tones[19], 0.0);
}

TEST(ToneTarget, ErrorsNameTheField) {
  EXPECT_NE(error_of(R"([{"op": "tone"}])").find("/shapes/0/ops/0: "), std::string::npos);
  EXPECT_NE(error_of(R"([{"op": "tone", "value": 0.5, "tones": [[1]]}])").find("exactly one"),
            std::string::npos);
  EXPECT_NE(error_of(R"([{"op": "tone", "tones": [[0, 1], [1]]}])").find("/shapes/0/ops/0/tones/1"),
            std::string::npos);
  EXPECT_NE(error_of(R"([{"op": "tone", "value": 2}])").find("/value"), std::string::npos);
  EXPECT_NE(error_of(R"([{"op": "tone", "value": 0.5, "drive": "ink"}])").find("/drive"),
            std::string::npos);
  const std::string missing = error_of(R"([{"op": "tone", "image": "no-such.png"}])");
  EXPECT_NE(missing.find("/image"), std::string::npos);
  EXPECT_NE(missing.find("no-such.png"), std::string::npos);
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("burin-tone-" + name)).string();
}

TEST(ToneTarget, ReadsPngAndJpegBySignature) {
  GreyImage ramp{16, 4, {}};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 16; ++x) ramp.darkness.push_back(x / 15.0);
  const std::string png = temp_path("ramp.png");
  save_grey_png(png, ramp);
  const GreyImage p = load_grey_image(png);
  ASSERT_EQ(p.width, 16);
  for (std::size_t i = 0; i < p.darkness.size(); ++i)
    EXPECT_NEAR(p.darkness[i], ramp.darkness[i], 0.5 / 255 + 1e-9);
  // A JPEG of the same ramp (libjpeg, quality 100, grey), stored under a .png name on purpose.
  const std::string jpg = temp_path("ramp-really-jpeg.png");
  {
    std::FILE* f = std::fopen(jpg.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    jpeg_compress_struct c{};
    jpeg_error_mgr err{};
    c.err = jpeg_std_error(&err);
    jpeg_create_compress(&c);
    jpeg_stdio_dest(&c, f);
    c.image_width = 16;
    c.image_height = 4;
    c.input_components = 1;
    c.in_color_space = JCS_GRAYSCALE;
    jpeg_set_defaults(&c);
    jpeg_set_quality(&c, 100, TRUE);
    jpeg_start_compress(&c, TRUE);
    JSAMPLE row[16];
    for (int x = 0; x < 16; ++x) row[x] = JSAMPLE(std::lround(255 * (1 - x / 15.0)));
    JSAMPROW rows[1] = {row};
    for (int y = 0; y < 4; ++y) jpeg_write_scanlines(&c, rows, 1);
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
    std::fclose(f);
  }
  const GreyImage j = load_grey_image(jpg);
  ASSERT_EQ(j.width, 16);
  ASSERT_EQ(j.height, 4);
  for (std::size_t i = 0; i < j.darkness.size(); ++i)
    EXPECT_NEAR(j.darkness[i], ramp.darkness[i], 3.0 / 255);
  // Neither: one message naming the file.
  const std::string txt = temp_path("not-an-image.png");
  {
    std::FILE* f = std::fopen(txt.c_str(), "wb");
    std::fputs("hello", f);
    std::fclose(f);
  }
  try {
    load_grey_image(txt);
    FAIL() << "read a text file as an image";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(txt), std::string::npos);
  }
  // A truncated JPEG is an error, not a crash.
  const std::string cut = temp_path("cut.jpg");
  std::filesystem::copy_file(jpg, cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, 40);
  EXPECT_THROW(load_grey_image(cut), std::runtime_error);
  for (const auto& f : {png, jpg, txt, cut}) std::filesystem::remove(f);
}

TEST(ToneTarget, DirectionFromTheImageFollowsEdges) {
  // A disc: dark inside radius 15 mm of the centre. Along its rim the edge tangent is
  // perpendicular to the radius; the shape's own direction (diagonal) must give way there.
  HatchingShape s = test::grid_shape({0, 0, 100, 50}, 50, 25);
  ToneTarget t;
  t.place = s.bbox;
  t.tone = GreyImage{200, 100, {}};
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 200; ++x)
      t.tone.darkness.push_back(std::hypot((x + 0.5) * 0.5 - 50, (y + 0.5) * 0.5 - 25) < 15 ? 1
                                                                                            : 0);
  direction_from_tone(s, t, 1.5);
  int checked = 0;
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) {
      const Vec2 p = s.cell_centre(c, r);
      const double d = std::hypot(p.x - 50, p.y - 25);
      if (std::abs(d - 15) > 1) continue;
      const double radial = std::atan2(p.y - 25, p.x - 50);
      const double along = tensor_angle(s.direction.at(c, r));
      EXPECT_LT(std::abs(std::abs(test::angle_diff(along, radial)) - M_PI / 2), 0.25)
          << "at " << p.x << "," << p.y;
      ++checked;
    }
  EXPECT_GT(checked, 20);
  // Far from the edge the structure tensor is zero: the shape's direction stays.
  EXPECT_EQ(s.direction.at(0, 0), Tensor{});
}

}  // namespace
}  // namespace burin
