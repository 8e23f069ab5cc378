// Knock-out by paint order (docs/scene-format.md, "Occlusion"): shapes later in a scene cut the
// hatching of the shapes below them. Marks are judged by occlusion_support.hpp's own
// point-in-polygon and distances.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "burin/base/error.hpp"
#include "burin/core/hatch.hpp"
#include "burin/core/marks_io.hpp"
#include "burin/core/mask_boolean.hpp"
#include "burin/core/scene_io.hpp"
#include "occlusion_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

constexpr double kEps = 1e-6;  // mm; clipped mark ends lie on the outline up to rounding
const Vec2 kCentre{100, 100};
constexpr double kRadius = 40;
constexpr double kLowerSpacing = 2;

Scene load(const json& doc) {
  return parse_scene_json(doc.dump(), "scene.json");
}

json square_under_disc() {
  return scene_json({shape_json("square", {rectangle(20, 20, 180, 180)}, kLowerSpacing, 0),
                     shape_json("disc", {circle(kCentre, kRadius)}, 3, 90)});
}

TEST(Occlusion, DiscKnocksOutTheSquareBelowIt) {
  const Scene scene = load(square_under_disc());
  const std::vector<Mark> marks = hatch_scene(scene, {});
  ASSERT_GT(marks_of(marks, 0), 20u);
  ASSERT_GT(marks_of(marks, 1), 5u);
  const std::vector<Polyline> disc{circle(kCentre, kRadius)};
  EXPECT_LT(worst_intrusion(marks, 0, disc, 0), kEps);
  // The disc itself is on top: nothing cuts it.
  EXPECT_NEAR(mask_area(scene.shapes[1].mask), mask_area(disc), 1e-9);
  EXPECT_NEAR(mask_area(scene.shapes[0].mask), 160.0 * 160 - mask_area(disc), 1e-6);
}

TEST(Occlusion, TheShapeBelowIsHatchedUpToTheOccludingEdge) {
  const std::vector<Mark> marks = hatch_scene(load(square_under_disc()), {});
  double worst = 0;
  for (int i = 0; i < 360; ++i) {
    const double a = 2 * std::numbers::pi * i / 360;
    const Vec2 q{kCentre.x + (kRadius + 0.05) * std::cos(a),
                 kCentre.y + (kRadius + 0.05) * std::sin(a)};
    worst = std::max(worst, mark_distance(q, marks, 0));
  }
  EXPECT_LE(worst, kLowerSpacing);
}

// Every shape alone on the page, its marks one after another: what burin drew before occlusion.
std::string marks_each_alone(const json& doc) {
  std::vector<Mark> all;
  for (std::size_t i = 0; i < doc["shapes"].size(); ++i) {
    json alone = doc;
    alone["shapes"] = json::array({doc["shapes"][i]});
    const Scene scene = load(alone);
    for (Mark& m : hatch_scene(scene, {})) {
      m.shape_index = int(i);
      all.push_back(std::move(m));
    }
  }
  std::ostringstream out;
  write_marks_json(out, all);
  return out.str();
}

std::string marks_text(const json& doc) {
  std::ostringstream out;
  write_marks_json(out, hatch_scene(load(doc), {}));
  return out.str();
}

TEST(Occlusion, NoneRestoresShapesHatchedAlone) {
  json doc = square_under_disc();
  const std::string occluded = marks_text(doc);
  doc["occlusion"] = "none";
  const std::string none = marks_text(doc);
  EXPECT_EQ(none, marks_each_alone(doc));
  EXPECT_NE(none, occluded);  // the scene overlaps: occlusion must have changed something
}

class ExampleSceneNone : public ::testing::TestWithParam<const char*> {};

TEST_P(ExampleSceneNone, NoneRestoresShapesHatchedAlone) {
  std::ifstream in(std::string(BURIN_SOURCE_DIR) + "/configs/scenes/" + GetParam());
  json doc = json::parse(in);
  doc["occlusion"] = "none";
  EXPECT_EQ(marks_text(doc), marks_each_alone(doc));
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExampleSceneNone,
                         ::testing::Values("default.json", "fig15-crosshatch.json",
                                           "fig09-fills.json", "illustration-a3.json"));

// Number of proper crossings between the spines of two shapes' marks.
std::size_t crossings(const std::vector<Mark>& marks, int a, int b) {
  auto segments = [&](int index) {
    std::vector<std::pair<Vec2, Vec2>> out;
    for (const Mark& m : marks)
      if (m.shape_index == index)
        for (std::size_t i = 1; i < m.points.size(); ++i)
          out.push_back({{m.points[i - 1].x, m.points[i - 1].y}, {m.points[i].x, m.points[i].y}});
    return out;
  };
  std::size_t n = 0;
  const auto sa = segments(a), sb = segments(b);
  for (const auto& [p, q] : sa)
    for (const auto& [r, s] : sb) {
      const double d1 = cross(q - p, r - p), d2 = cross(q - p, s - p);
      const double d3 = cross(s - r, p - r), d4 = cross(s - r, q - r);
      n += (d1 * d2 < 0) && (d3 * d4 < 0);
    }
  return n;
}

TEST(Occlusion, CrosshatchLayersOverlapButTheShapeAboveCutsThemAll) {
  json lower = shape_json("hatch", {rectangle(20, 20, 180, 180)}, 4, 10);  // off the axes
  lower["ops"] = json::array({{{"op", "crosshatch"}, {"angle", 90}, {"layers", 1}}});
  const Scene scene =
      load(scene_json({lower, shape_json("disc", {circle(kCentre, kRadius)}, 3, 90)}));
  ASSERT_EQ(scene.shapes.size(), 3u);
  EXPECT_EQ(scene.shapes[0].paint_layer, scene.shapes[1].paint_layer);
  const std::vector<Mark> marks = hatch_scene(scene, {});
  // Each copy keeps the whole visible square: the copies do not knock each other out.
  const double visible = 160.0 * 160 - mask_area({circle(kCentre, kRadius)});
  EXPECT_NEAR(mask_area(scene.shapes[0].mask), visible, 1e-6);
  EXPECT_NEAR(mask_area(scene.shapes[1].mask), visible, 1e-6);
  // 10 and 100 degree layers over the same area cross each other about (160/4)^2 times.
  EXPECT_GT(marks_of(marks, 0), 20u);
  EXPECT_GT(marks_of(marks, 1), 20u);
  EXPECT_GT(crossings(marks, 0, 1), 800u);
  for (int layer : {0, 1})
    EXPECT_LT(worst_intrusion(marks, layer, {circle(kCentre, kRadius)}, 0), kEps);
}

TEST(Occlusion, HaloKeepsTheMarksBelowAwayFromTheEdge) {
  for (double halo : {0.5, 3.0}) {
    json doc = square_under_disc();
    doc["shapes"][1]["halo"] = halo;
    const std::vector<Mark> marks = hatch_scene(load(doc), {});
    const std::vector<Polyline> disc{circle(kCentre, kRadius)};
    EXPECT_LT(worst_intrusion(marks, 0, disc, halo), kEps) << halo;
    // ... and no further than needed: still hatched up to the halo (within one spacing).
    double gap = 0;
    for (int i = 0; i < 360; ++i) {
      const double a = 2 * std::numbers::pi * i / 360;
      const double r = kRadius + halo + 0.05;
      gap = std::max(
          gap, mark_distance({kCentre.x + r * std::cos(a), kCentre.y + r * std::sin(a)}, marks, 0));
    }
    EXPECT_LE(gap, kLowerSpacing) << halo;
  }
}

TEST(Occlusion, SceneHaloIsTheDefaultAndAShapeOverridesIt) {
  json doc = square_under_disc();
  doc["halo"] = 4;
  const double grown = mask_area(load(doc).shapes[0].mask);
  doc["shapes"][1]["halo"] = 0;
  const double plain = mask_area(load(doc).shapes[0].mask);
  const double ring = std::numbers::pi * ((kRadius + 4) * (kRadius + 4) - kRadius * kRadius);
  EXPECT_NEAR(plain - grown, ring, 0.01 * ring);
}

TEST(Occlusion, NestedShapesEachKnockOutOnlyWhatIsAbove) {
  const std::vector<Polyline> big{circle(kCentre, 40)}, small{circle(kCentre, 15)};
  const Scene scene =
      load(scene_json({shape_json("square", {rectangle(20, 20, 180, 180)}, 2, 0),
                       shape_json("big", big, 2, 90), shape_json("small", small, 1.5, 45)}));
  const std::vector<Mark> marks = hatch_scene(scene, {});
  for (int i : {0, 1, 2}) EXPECT_GT(marks_of(marks, i), 3u) << i;
  EXPECT_LT(worst_intrusion(marks, 0, big, 0), kEps);
  EXPECT_LT(worst_intrusion(marks, 1, small, 0), kEps);
  // The ring is hatched: marks of "big" between the two discs.
  EXPECT_LE(mark_distance({kCentre.x + 27, kCentre.y}, marks, 1), 2.0);
  EXPECT_NEAR(mask_area(scene.shapes[1].mask), mask_area(big) - mask_area(small), 1e-6);
}

TEST(Occlusion, TouchingShapesKeepTheirMasksExactly) {
  const Polyline left = rectangle(20, 20, 100, 100);
  const Scene scene = load(scene_json(
      {shape_json("left", {left}, 2, 0), shape_json("right", {rectangle(100, 20, 180, 100)}, 2, 90),
       shape_json("corner", {rectangle(100, 100, 150, 150)}, 2, 45)}));
  ASSERT_EQ(scene.shapes[0].mask.size(), 1u);
  EXPECT_EQ(scene.shapes[0].mask[0], left);
  const std::vector<Mark> marks = hatch_scene(scene, {});
  for (int i : {0, 1, 2}) EXPECT_GT(marks_of(marks, i), 3u) << i;
}

TEST(Occlusion, AFullyCoveredShapeGetsNoMarksAndNoError) {
  const Scene scene = load(scene_json({shape_json("hidden", {rectangle(60, 60, 140, 140)}, 2, 0),
                                       shape_json("cover", {rectangle(20, 20, 180, 180)}, 2, 90)}));
  EXPECT_TRUE(scene.shapes[0].mask.empty());
  std::vector<Mark> marks;
  ASSERT_NO_THROW(marks = hatch_scene(scene, {}));
  EXPECT_EQ(marks_of(marks, 0), 0u);
  EXPECT_GT(marks_of(marks, 1), 20u);
}

TEST(Occlusion, TheShapeBelowShowsThroughAHoleInTheShapeAbove) {
  const std::vector<Polyline> ring{circle(kCentre, 50), circle(kCentre, 20)};
  const Scene scene = load(scene_json({shape_json("square", {rectangle(20, 20, 180, 180)}, 2, 0),
                                       shape_json("ring", ring, 2, 90)}));
  const std::vector<Mark> marks = hatch_scene(scene, {});
  EXPECT_LT(worst_intrusion(marks, 0, ring, 0), kEps);
  std::size_t through = 0;
  for (const Mark& m : marks)
    if (m.shape_index == 0)
      for (const MarkPoint& p : m.points) through += distance({p.x, p.y}, kCentre) < 19;
  EXPECT_GT(through, 10u);
  EXPECT_LE(mark_distance(kCentre, marks, 0), 2.0);
}

TEST(Occlusion, AShapeThatDoesNotOccludeSitsOnTopWithoutCutting) {
  json veil = shape_json("veil", {circle(kCentre, kRadius)}, 3, 90);
  veil["occludes"] = false;
  const std::vector<Polyline> top{rectangle(90, 90, 170, 170)};
  const Scene scene = load(scene_json({shape_json("square", {rectangle(20, 20, 180, 180)}, 2, 0),
                                       veil, shape_json("top", top, 2, 45)}));
  // The square loses only the top rectangle; the veil is cut by the top rectangle as usual.
  EXPECT_NEAR(mask_area(scene.shapes[0].mask), 160.0 * 160 - 80 * 80, 1e-6);
  const std::vector<Mark> marks = hatch_scene(scene, {});
  EXPECT_LE(mark_distance({80, 80}, marks, 0), 2.0);  // under the veil, outside the top
  EXPECT_LT(worst_intrusion(marks, 1, top, 0), kEps);
}

// Random discs and rectangles, some not occluding, some with halos: no shape's mark may enter
// a region (grown by its halo) of an occluding shape painted after it.
TEST(Occlusion, RandomScenesNeverDrawUnderAShapeAbove) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> pos(30, 170), size(10, 45), unit(0, 1);
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<json> shapes;
    std::vector<std::vector<Polyline>> masks;
    std::vector<double> halos;
    std::vector<bool> occludes;
    const int n = 2 + trial % 4;
    for (int i = 0; i < n; ++i) {
      const Vec2 c{pos(rng), pos(rng)};
      const double r = size(rng);
      const Polyline curve = unit(rng) < 0.5
                                 ? circle(c, r, 40)
                                 : rectangle(c.x - r, c.y - 0.6 * r, c.x + r, c.y + 0.6 * r);
      json s = shape_json("s" + std::to_string(i), {curve}, 1.5 + unit(rng), 180 * unit(rng));
      halos.push_back(unit(rng) < 0.4 ? 2 * unit(rng) : 0.0);
      occludes.push_back(unit(rng) < 0.8);
      s["halo"] = halos.back();
      s["occludes"] = bool(occludes.back());
      masks.push_back({curve});
      shapes.push_back(s);
    }
    const std::vector<Mark> marks = hatch_scene(load(scene_json(shapes)), {});
    for (int lower = 0; lower < n; ++lower)
      for (int upper = lower + 1; upper < n; ++upper) {
        if (!occludes[std::size_t(upper)]) continue;
        EXPECT_LT(
            worst_intrusion(marks, lower, masks[std::size_t(upper)], halos[std::size_t(upper)]),
            kEps)
            << "trial " << trial << ": shape " << lower << " under " << upper;
      }
  }
}

std::string error_of(const json& doc) {
  try {
    load(doc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Occlusion, BadKeysAreNamed) {
  json doc = square_under_disc();
  doc["occlusion"] = "sometimes";
  EXPECT_EQ(error_of(doc),
            "scene.json: /occlusion: expected \"paint-order\" or \"none\", got \"sometimes\"");
  doc = square_under_disc();
  doc["shapes"][1]["halo"] = -1;
  EXPECT_EQ(error_of(doc), "scene.json: /shapes/1/halo: expected a halo in mm, 0 ... 100, got -1");
  doc = square_under_disc();
  doc["shapes"][0]["occludes"] = 1;
  EXPECT_EQ(error_of(doc), "scene.json: /shapes/0/occludes: expected true or false, got a number");
  doc = square_under_disc();
  doc["occlusion"] = "paint-order";
  EXPECT_EQ(error_of(doc), "");
}

}  // namespace
}  // namespace burin::test
