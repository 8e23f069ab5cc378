// The committed example scenes (configs/scenes/*.json), loaded by the real scene loader and
// hatched with the default seeding, measured by the metrics of tests/core/metrics.hpp.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <string>

#include "burin/core/hatch.hpp"
#include "burin/core/scene_io.hpp"
#include "metrics.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

struct Expect {
  const char* file;
  double spacing_lo, spacing_hi;  // bounds on the spacing-ratio mean
  double cv_max, cavities_max, tangent_min;
};

// Per-scene bounds: tight where the fields are simple, looser where the scene is about tapering
// (fig21: marks converge on purpose) or coarse barriers (fig24, fig27).
const Expect kScenes[] = {
    {"fig02-mask.json", 0.97, 1.05, 0.06, 0.01, 0.99},
    {"fig02-barrier.json", 0.95, 1.08, 0.25, 0.02, 0.98},
    {"fig21-taper.json", 0.75, 1.10, 0.40, 0.03, 0.97},
    {"fig23-occupancy-barrier.json", 0.97, 1.05, 0.06, 0.02, 0.99},
    {"fig24-interpolation.json", 0.90, 1.10, 0.25, 0.03, 0.97},
    {"fig25-leak.json", 0.95, 1.08, 0.16, 0.02, 0.98},
    {"fig27-secondary-seeds.json", 0.93, 1.10, 0.12, 0.06, 0.98},
    {"fig33-spacing-constant.json", 0.97, 1.05, 0.05, 0.011, 0.99},
    {"fig33-spacing-gradient.json", 0.95, 1.08, 0.08, 0.02, 0.99},
    {"fig33-spacing-complex.json", 0.85, 1.10, 0.30, 0.03, 0.97},
    {"default.json", 0.90, 1.10, 0.15, 0.03, 0.97},
    // Wavy and radial fields converge by design (short tapering marks, as in the paper's
    // "Breeze"): their spacing spreads widely, but nothing is left empty.
    {"illustration-a3.json", 0.70, 1.10, 0.40, 0.03, 0.97},
};

std::string scene_path(const char* file) {
  return std::string(BURIN_SOURCE_DIR) + "/configs/scenes/" + file;
}

class ExampleScene : public ::testing::TestWithParam<Expect> {};

TEST_P(ExampleScene, MeetsItsQualityBounds) {
  const Expect e = GetParam();
  const Scene scene = load_scene(scene_path(e.file));
  const std::vector<Mark> marks = hatch_scene(scene, {});
  ASSERT_FALSE(marks.empty());
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    const HatchingShape& s = scene.shapes[i];
    std::vector<Mark> mine;
    for (const Mark& m : marks)
      if (m.shape_index == int(i)) mine.push_back(m);
    ASSERT_FALSE(mine.empty()) << s.name;
    const SpacingStats sp = spacing_ratio(s, mine);
    const double cav = cavity_fraction(s, mine);
    const double tan = tangent_agreement(s, mine, 8, 2 * std::max(s.cell_w(), s.cell_h()));
    std::printf(
        "%-30s %-10s marks %5zu spacing mean %.3f cv %.3f p5 %.3f p95 %.3f cavities "
        "%.4f tangents %.4f\n",
        e.file, s.name.c_str(), mine.size(), sp.mean, sp.cv, sp.p5, sp.p95, cav, tan);
    EXPECT_EQ(barrier_crossings(s, mine), 0u) << s.name;
    EXPECT_EQ(points_outside_mask(s, mine), 0u) << s.name;
    EXPECT_GE(tan, e.tangent_min) << s.name;
    EXPECT_LE(cav, e.cavities_max) << s.name;
    if (sp.samples < 50) continue;  // shapes too thin for interior samples
    EXPECT_GE(sp.mean, e.spacing_lo) << s.name;
    EXPECT_LE(sp.mean, e.spacing_hi) << s.name;
    EXPECT_LE(sp.cv, e.cv_max) << s.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Configs, ExampleScene, ::testing::ValuesIn(kScenes),
                         [](const ::testing::TestParamInfo<Expect>& param_info) {
                           std::string name = param_info.param.file;
                           name = name.substr(0, name.find('.'));
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

// Fig. 33: the paper's grid seeding was less even than neighbour seeding (gradient square CV
// 0.194 against 0.014); with snapped grid seeds and the gap fill it is as even. Line seeding
// too, since its seed walk steps by the spacing at each new seed (CV 0.29 on the gradient
// square when it stepped by the last seed's).
TEST(ExampleScenes, GridSeedingIsAsEvenAsNeighbourOnFig33) {
  for (const char* file : {"fig33-spacing-constant.json", "fig33-spacing-gradient.json",
                           "fig33-spacing-complex.json"}) {
    const Scene scene = load_scene(scene_path(file));
    double cv[3] = {};
    for (Seeding seeding : {Seeding::grid, Seeding::line, Seeding::neighbour}) {
      HatchOptions o;
      o.seeding = seeding;
      const std::vector<Mark> marks = hatch_scene(scene, o);
      const SpacingStats sp = spacing_ratio(scene.shapes[0], marks);
      cv[int(seeding)] = sp.cv;
      std::printf(
          "%-30s %-9s marks %5zu spacing mean %.3f cv %.3f p5 %.3f p95 %.3f cavities %.4f\n", file,
          seeding == Seeding::grid   ? "grid"
          : seeding == Seeding::line ? "line"
                                     : "neighbour",
          marks.size(), sp.mean, sp.cv, sp.p5, sp.p95, cavity_fraction(scene.shapes[0], marks));
    }
    EXPECT_LE(cv[int(Seeding::grid)], cv[int(Seeding::neighbour)] + 0.01) << file;
    EXPECT_LE(cv[int(Seeding::line)], cv[int(Seeding::neighbour)] + 0.01) << file;
    if (std::string(file) != "fig33-spacing-complex.json") {
      EXPECT_LE(cv[int(Seeding::line)], 0.02) << file;
    }
  }
}

// The benchmark scene is "about 3,500 marks over eight shapes on A3" (the scale of the
// paper's Table 1, 3,425 marks): the scene file keeps that size.
TEST(ExampleScenes, IllustrationA3IsAboutThirtyFiveHundredMarksOverEightShapesOnA3) {
  const Scene scene = load_scene(scene_path("illustration-a3.json"));
  EXPECT_EQ(scene.shapes.size(), 8u);
  EXPECT_EQ(scene.canvas_width, 297);
  EXPECT_EQ(scene.canvas_height, 420);
  const std::size_t marks = hatch_scene(scene, {}).size();
  std::printf("illustration-a3.json: %zu marks\n", marks);
  EXPECT_GE(marks, 3300u);
  EXPECT_LE(marks, 3700u);
}

}  // namespace
}  // namespace burin::test
