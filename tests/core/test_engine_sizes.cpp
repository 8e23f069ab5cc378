// Measured capacities (EngineSizes, what `burin pack` sends the firmware): a run capped at the
// high-water marks of a run under the shape's bounds takes the same path, so it emits the same
// marks bit for bit, in a fraction of the arena; caps below them end in a status or in dropped
// candidates, never in a write outside the arena.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "burin/core/scene_io.hpp"
#include "shape_builder.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

std::vector<std::string> scene_files() {
  std::vector<std::string> files;
  const std::string root = BURIN_SOURCE_DIR;
  for (const char* name : {"default",
                           "fig02-barrier",
                           "fig02-mask",
                           "fig07-create",
                           "fig09-fills",
                           "fig11-direction-fills",
                           "fig12-radial-direction",
                           "fig15-crosshatch",
                           "fig17-blend",
                           "fig18-blend-barrier",
                           "fig19-multidir",
                           "fig20-pocket",
                           "fig21-taper",
                           "fig23-occupancy-barrier",
                           "fig24-interpolation",
                           "fig25-leak",
                           "fig27-secondary-seeds",
                           "fig33-spacing-complex",
                           "fig33-spacing-constant",
                           "fig33-spacing-gradient",
                           "barrier-width-only",
                           "barrier-taper",
                           "occlusion",
                           "layout-landscape"})
    files.push_back(root + "/configs/scenes/" + name + ".json");
  files.push_back(root + "/tests/data/firmware/square-50mm.json");
  files.push_back(root + "/tests/data/scenes/planning-vortex.json");
  // More scene files to check, separated by ':' (the firmware's 50 mm shapes, for one).
  if (const char* more = std::getenv("BURIN_SIZES_SCENES")) {
    std::stringstream list(more);
    for (std::string f; std::getline(list, f, ':');)
      if (!f.empty()) files.push_back(f);
  }
  return files;
}

void expect_same_marks(const std::vector<Mark>& a, const std::vector<Mark>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].points.size(), b[i].points.size()) << "mark " << i;
    for (std::size_t k = 0; k < a[i].points.size(); ++k) {
      const MarkPoint &p = a[i].points[k], &q = b[i].points[k];
      ASSERT_TRUE(p.x == q.x && p.y == q.y && p.width == q.width) << "mark " << i << " point " << k;
    }
  }
}

TEST(EngineSizes, MeasuredCapsGiveTheSameMarksInLessMemory) {
  for (const std::string& file : scene_files()) {
    const Scene scene = load_scene(file);
    for (Seeding seeding : {Seeding::neighbour, Seeding::grid, Seeding::line}) {
      for (const HatchingShape& s : scene.shapes) {
        SCOPED_TRACE(file + " " + s.name + " seeding " + std::to_string(int(seeding)));
        EngineOptions o;
        o.seeding = seeding;
        const EngineResult bound = run_shape(s, o);
        ASSERT_EQ(bound.run.status, EngineStatus::ok);
        o.sizes = measured_sizes(bound.run);
        const EngineResult capped = run_shape(s, o);
        ASSERT_EQ(capped.run.status, EngineStatus::ok);
        EXPECT_LT(capped.bytes, bound.bytes);
        expect_same_marks(bound.marks, capped.marks);
        EXPECT_EQ(capped.run.neighbours_dropped, bound.run.neighbours_dropped);
        EXPECT_EQ(capped.run.seeds_tried, bound.run.seeds_tried);
      }
    }
  }
}

}  // namespace
}  // namespace burin::test
