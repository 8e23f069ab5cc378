// Barrier roles through every way in: scene JSON objects (and their refusals), the recipe's
// barrier op, Inkscape labels, and the job format (kept exactly, damaged roles refused).
#include <gtest/gtest.h>

#include <string>

#include "aligned_job.hpp"
#include "burin/base/error.hpp"
#include "burin/core/job.hpp"
#include "burin/core/job_writer.hpp"
#include "burin/core/scene_io.hpp"
#include "test_scene_support.hpp"
#include "test_svg_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

std::string scene_with(const std::string& barriers, const std::string& ops = "[]") {
  return R"({"burin": 1, "canvas": {"width": 100, "height": 100}, "shapes": [{"name": "s",
    "mask": [[[0, 0], [100, 0], [100, 100], [0, 100]]], "width": 0.5, "spacing": 2,
    "direction": 0, "barriers": )" +
         barriers + R"(, "ops": )" + ops + "}]}";
}

std::string load_error(const std::string& text) {
  return test::load_error(text, "s.json");
}

TEST(BarrierRolesIo, SceneJsonObjectsGiveRolesPolylinesStayOrdinary) {
  const Scene plain = parse_scene_json(scene_with("[[[10, 0], [10, 100]]]"), "s.json");
  EXPECT_TRUE(plain.shapes[0].barrier_roles.empty());
  const Scene s = parse_scene_json(
      scene_with(R"([[[10, 0], [10, 100]], {"curve": [[50, 0], [50, 100]], "splits": ["width",
      "spacing"]}, {"curve": [[80, 0], [80, 100]], "taper": 2.5}])"),
      "s.json");
  const auto& roles = s.shapes[0].barrier_roles;
  ASSERT_EQ(roles.size(), 3u);
  EXPECT_TRUE(roles[0].ordinary());
  EXPECT_EQ(roles[1].flags, kSplitsWidth | kSplitsSpacing);
  EXPECT_FALSE(roles[1].stops());
  EXPECT_EQ(roles[2].flags, kOrdinaryBarrier);
  EXPECT_EQ(roles[2].taper, 2.5);
}

TEST(BarrierRolesIo, SceneJsonRefusesRolesThatMeanNothing) {
  EXPECT_NE(load_error(scene_with(R"([{"curve": [[0, 0], [9, 9]], "splits": ["tone"]}])"))
                .find("/shapes/0/barriers/0/splits/0: expected \"width\", \"spacing\" or "
                      "\"direction\""),
            std::string::npos);
  EXPECT_NE(load_error(scene_with(R"([{"curve": [[0, 0], [9, 9]], "splits": ["width"],
            "stops": true}])"))
                .find("/shapes/0/barriers/0/stops: a barrier that stops streamlines splits "
                      "every field"),
            std::string::npos);
  EXPECT_NE(load_error(scene_with(R"([{"curve": [[0, 0], [9, 9]], "splits": ["width"],
            "taper": 2}])"))
                .find("/shapes/0/barriers/0/taper: only a barrier that stops"),
            std::string::npos);
  EXPECT_NE(load_error(scene_with(R"([{"curve": [[0, 0], [9, 9]], "taper": -1}])"))
                .find("/shapes/0/barriers/0/taper: expected a taper length"),
            std::string::npos);
  EXPECT_NE(load_error(scene_with(R"([{"splits": ["width"]}])")).find("/shapes/0/barriers/0"),
            std::string::npos);
}

TEST(BarrierRolesIo, TheBarrierOpAddsARoleLaterBlendsRespect) {
  // A width blend left of a width-only barrier: the cells right of it keep their width.
  const Scene s = parse_scene_json(
      scene_with("[]", R"([{"op": "barrier", "curve": [[50, 0], [50, 100]], "splits":
        ["width"]}, {"op": "blend", "field": "width", "stroke": [[30, 10], [30, 90]],
        "radius": 60, "width": 2}, {"op": "blend", "field": "spacing", "stroke": [[30, 10],
        [30, 90]], "radius": 60, "spacing": 3}])"),
      "s.json");
  const HatchingShape& h = s.shapes[0];
  ASSERT_EQ(h.barriers.size(), 1u);
  ASSERT_EQ(h.barrier_roles.size(), 1u);
  EXPECT_EQ(h.barrier_roles[0].flags, kSplitsWidth);
  const int row = h.rows / 2, right = h.cols * 3 / 4;
  EXPECT_EQ(h.width.at(right, row), 0.5);      // behind the barrier for width
  EXPECT_GT(h.spacing.at(right, row), 2.001);  // the spacing blend passed it
}

TEST(BarrierRolesIo, InkscapeLabelWordsGiveTheRole) {
  const Scene s = parse_svg_scene(
      test::drawing(R"(<path id="p1" inkscape:label="barrier width" d="M 50 0 L 50 100"/>
        <path id="p2" inkscape:label="barrier-left taper=3" d="M 20 0 L 20 100"/>
        <path id="barrier3" d="M 80 0 L 80 100"/>)"),
      "t.svg");
  const auto& roles = s.shapes[0].barrier_roles;
  ASSERT_EQ(roles.size(), 3u);
  EXPECT_EQ(roles[0].flags, kSplitsWidth);
  EXPECT_EQ(roles[1].flags, kOrdinaryBarrier);
  EXPECT_EQ(roles[1].taper, 3);
  EXPECT_TRUE(roles[2].ordinary());
  EXPECT_NE(
      test::import_error(
          test::drawing(R"(<path id="p1" inkscape:label="barrier taper=x" d="M 50 0 L 50 100"/>)"))
          .find("expected a length in mm after taper="),
      std::string::npos);
}

TEST(BarrierRolesIo, JobsCarryRolesExactlyAndRefuseDamagedOnes) {
  const Scene scene =
      load_scene(std::string(BURIN_SOURCE_DIR) + "/configs/scenes/barrier-width-only.json");
  Aligned job(pack_job(scene, {}));
  JobHeader h;
  ASSERT_EQ(check_job(job.data(), job.size, h), JobStatus::ok);
  JobShapes shapes(job.data(), h);
  ShapeView v;
  ASSERT_TRUE(shapes.next(v));
  ASSERT_NE(v.barrier_roles, nullptr);
  EXPECT_EQ(v.barrier_roles[0].flags, kSplitsWidth);
  EXPECT_EQ(v.barrier_roles[0].taper, 0);
  // The role's flags byte: stopping with a field left out is refused.
  const std::size_t at =
      std::size_t(reinterpret_cast<const std::uint8_t*>(v.barrier_roles) - job.data());
  job.data()[at] = kStops | kSplitsWidth;
  const std::uint32_t crc =
      crc32_update(crc32_update(0, job.data(), 28), job.data() + 32, job.size - 32);
  std::memcpy(job.data() + 28, &crc, 4);
  EXPECT_EQ(check_job(job.data(), job.size, h), JobStatus::bad_record);
}

}  // namespace
}  // namespace burin
