// The engine's bounded structures at and past their limits: a neighbour ring too small for the
// scene drops candidates (counted), deterministically, and grid seeding still covers the
// shape; a point cap ends the run with too_many_points. The high-water figures EngineRun
// reports are checked against a run that is not capped.
#include <gtest/gtest.h>

#include <memory>

#include "burin/core/scene_io.hpp"
#include "metrics.hpp"
#include "shape_builder.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

HatchingShape square_50mm() {
  return load_scene(std::string(BURIN_SOURCE_DIR) + "/tests/data/firmware/square-50mm.json")
      .shapes.at(0);
}

TEST(EngineCapacity, HighWaterMarksStayWithinCapacities) {
  const HatchingShape s = square_50mm();
  const EngineResult r = run_shape(s, EngineOptions{});
  ASSERT_EQ(r.run.status, EngineStatus::ok);
  EXPECT_EQ(r.run.neighbours_dropped, 0u);
  EXPECT_GT(r.run.peak_neighbours, 0u);
  EXPECT_LE(r.run.peak_neighbours, r.run.neighbour_capacity);
  EXPECT_GE(r.run.peak_points, total_points(r.marks) - r.marks.size());  // clipping adds ends
  EXPECT_LE(r.run.peak_points, r.run.point_capacity);
  EXPECT_LE(r.run.peak_runs, r.run.peak_points);
  EXPECT_GT(r.run.peak_line, 4u);
  EXPECT_LE(r.run.peak_line, r.run.line_capacity);
}

TEST(EngineCapacity, FullNeighbourRingDropsCandidatesAndGridSeedingCoversTheShape) {
  const HatchingShape s = square_50mm();
  const EngineResult free_run = run_shape(s, EngineOptions{});
  EngineOptions tight;
  tight.sizes.neighbours = 8;
  const EngineResult a = run_shape(s, tight), b = run_shape(s, tight);
  ASSERT_EQ(a.run.status, EngineStatus::ok);
  EXPECT_EQ(a.run.neighbour_capacity, 8u);
  EXPECT_LE(a.run.peak_neighbours, 8u);
  EXPECT_GT(a.run.neighbours_dropped, 100u);
  EXPECT_LT(a.bytes, free_run.bytes);
  // Deterministic: the same drops give the same marks.
  ASSERT_EQ(a.marks.size(), b.marks.size());
  for (std::size_t i = 0; i < a.marks.size(); ++i) {
    ASSERT_EQ(a.marks[i].points.size(), b.marks[i].points.size());
    for (std::size_t k = 0; k < a.marks[i].points.size(); ++k) {
      const MarkPoint &p = a.marks[i].points[k], &q = b.marks[i].points[k];
      EXPECT_TRUE(p.x == q.x && p.y == q.y && p.width == q.width) << "mark " << i;
    }
  }
  // Cover and spacing as good as without drops (the bounds of the example-scene tests).
  EXPECT_LE(cavity_fraction(s, a.marks), 0.01);
  const SpacingStats sp = spacing_ratio(s, a.marks);
  EXPECT_GE(sp.mean, 0.95);
  EXPECT_LE(sp.mean, 1.08);
  EXPECT_EQ(points_outside_mask(s, a.marks), 0u);
}

TEST(EngineCapacity, PointCapEndsTheRunWithAStatus) {
  const HatchingShape s = square_50mm();
  EngineOptions capped;
  capped.sizes.points = 300;
  const EngineResult r = run_shape(s, capped);
  EXPECT_EQ(r.run.status, EngineStatus::too_many_points);
  EXPECT_EQ(r.run.point_capacity, 300u);
}

}  // namespace
}  // namespace burin::test
