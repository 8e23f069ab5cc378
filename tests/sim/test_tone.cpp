// The tone metric on plots of tone targets (docs/tone.md): a white-to-black ramp across A4 and
// constant patches, hatched, planned and drawn by the raster, against the target blurred alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "burin/core/marks_io.hpp"
#include "burin/core/tone_target.hpp"

#include "tone_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using tone_test::plot_tone;

constexpr double kX0 = 10, kY0 = 10, kX1 = 200, kY1 = 287;  // the shape on A4, mm

std::string rect_scene(const std::string& tone_op) {
  const std::string r = "[[" + std::to_string(kX0) + "," + std::to_string(kY0) + "],[" +
                        std::to_string(kX1) + "," + std::to_string(kY0) + "],[" +
                        std::to_string(kX1) + "," + std::to_string(kY1) + "],[" +
                        std::to_string(kX0) + "," + std::to_string(kY1) + "]]";
  return R"({"burin":1,"canvas":{"width":210,"height":297},"shapes":[{"name":"ramp","mask":[)" + r +
         R"(],"width":0.3,"spacing":2,"direction":30,"ops":[)" + tone_op + "]}]}";
}

// 256 rows from white (top) to black (bottom), one column.
GreyImage ramp(int rows) {
  GreyImage g{1, rows, {}};
  for (int i = 0; i < rows; ++i) g.darkness.push_back(double(i) / (rows - 1));
  return g;
}

std::string tones_json(const GreyImage& g) {
  std::string s = "[";
  for (std::size_t i = 0; i < g.darkness.size(); ++i)
    s += (i ? ",[" : "[") + std::to_string(g.darkness[i]) + "]";
  return s + "]";
}

struct RampFigures {
  double mae = 1, rho = 0, sigma = 0;
};

// The ramp hatched with the tone driving `drive`: the MAE over the shape (clear of the blur's
// reach past its edge) and the rank correlation of the blurred plot's row means with the rows.
RampFigures ramp_figures(const char* drive) {
  const GreyImage target = ramp(256);
  const auto plot =
      plot_tone(rect_scene(R"({"op":"tone","cell":1,"nib":0.3,"drive":")" + std::string(drive) +
                           R"(","tones":)" + tones_json(target) + "}"));
  const BBox shape{kX0, kY0, kX1, kY1};
  const auto tgt = sim::target_picture(target, shape, plot.picture.width, plot.picture.height, 10);
  // The metric's region keeps clear of the blur's reach past the shape's edge (3 sigma).
  const double m = 3 * plot.sigma;
  const BBox inner{kX0 + m, kY0 + m, kX1 - m, kY1 - m};
  const sim::ToneError e = sim::tone_error(plot.picture, tgt, inner, plot.sigma);
  sim::TonePicture blurred = plot.picture;
  sim::blur(blurred, plot.sigma);
  std::vector<double> rows, tones;
  for (int y = int(inner.y0 * 10); y < int(inner.y1 * 10); ++y) {
    double sum = 0;
    int n = 0;
    for (int x = int(inner.x0 * 10); x < int(inner.x1 * 10); ++x, ++n)
      sum += blurred.tone[std::size_t(y) * blurred.width + x];
    rows.push_back(y);
    tones.push_back(sum / n);
  }
  const RampFigures f{e.mae, sim::spearman(rows, tones), plot.sigma};
  std::printf(
      "ramp, %s drive: sigma %.2f mm, MAE %.4f, mean plot %.3f target %.3f, Spearman %.4f "
      "over %zu rows\n",
      drive, f.sigma, f.mae, e.mean_plot, e.mean_target, f.rho, rows.size());
  return f;
}

// Each drive of docs/tone.md ("The inverse") on the ramp. Targets: MAE <= 0.03 and the plotted
// tone monotone along the ramp (rho >= 0.99), held for every drive; figures in docs/tone.md,
// "Measurements". The width and both drives meet them since tone shapes' passes follow the
// local width (they were 0.0653 and 0.0462 with passes from the widest point).
struct Drive {
  const char* name;
  double max_mae, min_rho;
};
class ToneRamp : public ::testing::TestWithParam<Drive> {};

TEST_P(ToneRamp, RampAcrossA4IsMatchedAndMonotone) {
  const RampFigures f = ramp_figures(GetParam().name);
  RecordProperty("mae", std::to_string(f.mae));
  RecordProperty("rho", std::to_string(f.rho));
  EXPECT_LE(f.mae, GetParam().max_mae);
  EXPECT_GE(f.rho, GetParam().min_rho);
}

INSTANTIATE_TEST_SUITE_P(Drives, ToneRamp,
                         ::testing::Values(Drive{"spacing", 0.03, 0.99}, Drive{"width", 0.03, 0.99},
                                           Drive{"both", 0.03, 0.99}),
                         [](const auto& p) { return std::string(p.param.name); });

// The planner draws a tone shape's passes following the local width (docs/planning.md), and
// only a tone shape's: the marks of every layer carry the flag, a plain shape's marks do not.
TEST(Tone, OnlyToneShapesPassesFollowTheWidth) {
  const std::string plain =
      R"({"burin":1,"canvas":{"width":100,"height":100},"shapes":[{"name":"p","mask":[[[10,10],[90,10],[90,90],[10,90]]],"width":0.6,"spacing":2,"direction":30)";
  const std::vector<Mark> toned =
      hatch_scene(parse_scene_json(plain + R"(,"ops":[{"op":"tone","value":0.6}]}]})", "t.json"),
                  HatchOptions{});
  const std::vector<Mark> untoned = hatch_scene(parse_scene_json(plain + "}]}", "p.json"), {});
  ASSERT_FALSE(toned.empty());
  ASSERT_FALSE(untoned.empty());
  for (const Mark& m : toned) EXPECT_TRUE(m.passes_follow_width) << m.shape;
  for (const Mark& m : untoned) EXPECT_FALSE(m.passes_follow_width) << m.shape;
}

// Greatest distance of a point of `a` from the polyline `b`.
double farthest_from(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double worst = 0;
  for (const Vec2& p : a) {
    double near = b.empty() ? HUGE_VAL : distance(p, b[0]);
    for (std::size_t j = 1; j < b.size(); ++j) {
      const Vec2 u = b[j] - b[j - 1];
      const double len2 = dot(u, u);
      const double t = len2 > 0 ? std::clamp(dot(p - b[j - 1], u) / len2, 0.0, 1.0) : 0;
      near = std::min(near, distance(p, b[j - 1] + u * t));
    }
    worst = std::max(worst, near);
  }
  return worst;
}

// A tone shape's marks through a marks file (burin hatch -o marks.json, read back) plan as the
// hatched marks do: the file keeps Mark::passes_follow_width. Without it the passes would sit
// where a plain mark's do, which the last check shows the comparison would catch.
TEST(Tone, MarksFileKeepsThePassesFollowingTheWidth) {
  const std::string scene =
      R"({"burin":1,"canvas":{"width":100,"height":100},"shapes":[{"name":"p","mask":[[[10,10],[60,10],[60,60],[10,60]]],"width":0.3,"spacing":2,"direction":30,"ops":[{"op":"tone","cell":5,"nib":0.3,"drive":"width","tones":[[0.1,0.3,0.5,0.7,0.9]]}]}]})";
  const std::vector<Mark> direct = hatch_scene(parse_scene_json(scene, "t.json"), HatchOptions{});
  ASSERT_FALSE(direct.empty());
  std::ostringstream file;
  write_marks_json(file, direct);
  const std::vector<Mark> back = parse_marks_json(file.str(), "marks.json");
  std::vector<Mark> flagless = back;
  for (Mark& m : flagless) m.passes_follow_width = false;
  gcode::PlanOptions po;
  po.improve = false;
  MachineProfile profile = tone_test::servo_profile();
  profile.simplify_tolerance = 0;  // no point kept or dropped by a 0.1 um move
  const gcode::Plan want = plan_marks(direct, profile, po);
  // Greatest distance of a pen-down point of one plan from the same path of the other, both
  // ways, or infinity when their path counts differ. The file rounds to 0.1 um, which may add
  // or drop a point where a pass starts (on the same line), so points are not paired.
  auto apart = [&](const gcode::Plan& got) {
    if (got.paths.size() != want.paths.size()) return HUGE_VAL;
    double d = 0;
    for (std::size_t i = 0; i < want.paths.size(); ++i) {
      const auto &a = want.paths[i].points, &b = got.paths[i].points;
      d = std::max({d, farthest_from(a, b), farthest_from(b, a)});
    }
    return d;
  };
  // Within 5 um (a 60th of the nib): where a pass starts or stops, a 0.1 um change of the
  // width moves the crossing along the spine by that over the width's slope (2 um measured).
  EXPECT_LT(apart(plan_marks(back, profile, po)), 5e-3);
  EXPECT_GT(apart(plan_marks(flagless, profile, po)), 0.05);
}

// Constant patches across the tone range, one to four layers: the plotted mean tone against the
// target (the calibration of the model's packing, docs/tone.md).
TEST(Tone, ConstantPatchesHaveTheirTone) {
  for (double t : {0.08, 0.2, 0.34, 0.5, 0.7, 0.9}) {
    const std::string scene =
        R"({"burin":1,"canvas":{"width":210,"height":297},"shapes":[{"name":"p","mask":[[[20,20],[120,20],[120,120],[20,120]]],"width":0.3,"spacing":2,"direction":30,"ops":[{"op":"tone","value":)" +
        std::to_string(t) + "}]}]}";
    const auto plot = plot_tone(scene);
    const BBox inner{30, 30, 110, 110};
    const GreyImage one{1, 1, {t}};
    const auto tgt =
        sim::target_picture(one, {20, 20, 120, 120}, plot.picture.width, plot.picture.height, 10);
    const sim::ToneError e = sim::tone_error(plot.picture, tgt, inner, 1.0);
    std::printf("patch %.2f: %zu layers, plotted %.4f (ratio %.3f)\n", t, plot.scene.shapes.size(),
                e.mean_plot, e.mean_plot / t);
    EXPECT_NEAR(e.mean_plot, t, 0.03) << t;
  }
}

// Real photographs shipped by Debian (python3-skimage's sample data; scripts/install-deps.sh):
// camera (CC0, Lav Varshney), astronaut (NASA, public domain), coffee (CC0, Rachel Michetti) and
// rocket (SpaceX, public domain; a JPEG), each fitted onto A4 by burin's picture path.
// Thresholds: the target is 0.05 each, met by all four with every drive; each test holds its
// photograph near the figure measured (docs/tone.md, "Measurements") so that a regression
// shows. Spacing drive: camera 0.0104, astronaut 0.0145, coffee 0.0156, rocket 0.0274; width:
// 0.0151, 0.0219, 0.0161, 0.0055; both: 0.0141, 0.0182, 0.0160, 0.0104.
struct Photo {
  const char* file;
  double max_mae;
  tone::Drive drive = tone::Drive::spacing;
};
class TonePhoto : public ::testing::TestWithParam<Photo> {};

TEST_P(TonePhoto, PlotMatchesThePicture) {
  const std::string path =
      std::string("/usr/lib/python3/dist-packages/skimage/data/") + GetParam().file;
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " missing: run scripts/install-deps.sh";
  PictureOptions options;
  options.settings.drive = GetParam().drive;
  const Scene scene = picture_scene(path, options);
  const auto plot = tone_test::plot_scene(scene);
  const HatchingShape& shape = plot.scene.shapes.front();
  const auto tgt = sim::target_picture(load_grey_image(path), shape.bbox, plot.picture.width,
                                       plot.picture.height, 10);
  const sim::ToneError e = sim::tone_error(plot.picture, tgt, shape.bbox, plot.sigma);
  const tone::Drive d = GetParam().drive;
  std::printf("%s, %s drive: sigma %.2f mm, MAE %.4f (mean plot %.3f, target %.3f), %zu paths\n",
              GetParam().file,
              d == tone::Drive::width  ? "width"
              : d == tone::Drive::both ? "both"
                                       : "spacing",
              plot.sigma, e.mae, e.mean_plot, e.mean_target, plot.plan.paths.size());
  EXPECT_LE(e.mae, GetParam().max_mae);
}

INSTANTIATE_TEST_SUITE_P(Debian, TonePhoto,
                         ::testing::Values(Photo{"camera.png", 0.015}, Photo{"astronaut.png", 0.02},
                                           Photo{"coffee.png", 0.02}, Photo{"rocket.jpg", 0.035},
                                           Photo{"camera.png", 0.02, tone::Drive::width},
                                           Photo{"astronaut.png", 0.027, tone::Drive::width},
                                           Photo{"coffee.png", 0.021, tone::Drive::width},
                                           Photo{"rocket.jpg", 0.01, tone::Drive::width},
                                           Photo{"camera.png", 0.019, tone::Drive::both},
                                           Photo{"astronaut.png", 0.023, tone::Drive::both},
                                           Photo{"coffee.png", 0.021, tone::Drive::both},
                                           Photo{"rocket.jpg", 0.015, tone::Drive::both}),
                         [](const auto& p) {
                           std::string n = p.param.file;
                           const tone::Drive d = p.param.drive;
                           return n.substr(0, n.find('.')) + (d == tone::Drive::width  ? "_width"
                                                              : d == tone::Drive::both ? "_both"
                                                                                       : "");
                         });

}  // namespace
}  // namespace burin
