// Engine contract: statuses instead of crashes, exact arena sizing, determinism, build flags,
// minimum length, tapering, and marks staying inside the mask and the bbox.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "burin/core/hatch.hpp"
#include "metrics.hpp"
#include "shape_builder.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::core::engine {
extern const bool kBuiltWithoutExceptionsAndRtti;
}

namespace burin::test {
namespace {

TEST(EngineBasics, EngineTranslationUnitsBuildWithoutExceptionsAndRtti) {
  // no_exceptions_guard.cpp #errors out when compiled with exceptions or RTTI; linking its
  // symbol here proves that file was compiled into the engine target.
  EXPECT_TRUE(engine::kBuiltWithoutExceptionsAndRtti);
}

TEST(EngineBasics, InvalidShapesAreAStatus) {
  HatchingShape s = square_shape(10, 4, 1, 0.2, 0);
  s.spacing.values[3] = 0;
  EXPECT_EQ(engine_bytes_needed(s, {}), 0u);
  std::byte buf[64];
  EXPECT_EQ(run_engine(s, {}, buf, sizeof buf, {}).status, EngineStatus::invalid_shape);
  HatchingShape empty;
  EXPECT_EQ(run_engine(empty, {}, buf, sizeof buf, {}).status, EngineStatus::invalid_shape);
  HatchingShape wrong = square_shape(10, 4, 1, 0.2, 0);
  wrong.width.values.pop_back();
  EXPECT_EQ(run_engine(wrong, {}, buf, sizeof buf, {}).status, EngineStatus::invalid_shape);
}

TEST(EngineBasics, ArenaTooSmallIsExhaustedNotUndefined) {
  const HatchingShape s = square_shape(30, 15, 1, 0.2, 10);
  const std::size_t bytes = engine_bytes_needed(s, {});
  std::unique_ptr<std::byte[]> arena(new std::byte[bytes]);
  // bytes_needed includes 63 bytes of slack for aligning an arbitrary buffer; below that the
  // carve cannot fit whatever the alignment.
  EXPECT_EQ(run_engine(s, {}, arena.get(), bytes - 64, {}).status, EngineStatus::arena_exhausted);
  EXPECT_EQ(run_engine(s, {}, nullptr, bytes, {}).status, EngineStatus::arena_exhausted);
  // Any alignment of the arena works with exactly bytes_needed bytes.
  std::unique_ptr<std::byte[]> shifted(new std::byte[bytes + 7]);
  for (std::size_t shift : {0u, 1u, 3u, 7u})
    EXPECT_EQ(run_engine(s, {}, shifted.get() + shift, bytes, {}).status, EngineStatus::ok);
}

TEST(EngineBasics, PointCapacityReachedIsAStatus) {
  const HatchingShape s = square_shape(30, 15, 1, 0.2, 10);
  EngineOptions o;
  o.sizes.points = 200;
  const std::size_t bytes = engine_bytes_needed(s, o);
  std::unique_ptr<std::byte[]> arena(new std::byte[bytes]);
  const EngineRun run = run_engine(s, o, arena.get(), bytes, {});
  EXPECT_EQ(run.status, EngineStatus::too_many_points);
  EXPECT_LE(run.points, 200u);
}

TEST(EngineBasics, SameInputGivesByteIdenticalMarks) {
  HatchingShape s = square_shape(60, 30, 1.5, 0.3, 25);
  s.barriers = {{{5, 20}, {55, 35}}};
  set_directions(s, [](Vec2 c) { return tensor_vec({c.y - 30, 30 - c.x + 0.1}); });
  for (Seeding seeding : {Seeding::neighbour, Seeding::grid, Seeding::line}) {
    const EngineResult a = run_shape(s, seeding), b = run_shape(s, seeding);
    ASSERT_EQ(a.run.status, EngineStatus::ok);
    ASSERT_EQ(a.marks.size(), b.marks.size());
    ASSERT_GT(a.marks.size(), 10u);
    for (std::size_t i = 0; i < a.marks.size(); ++i) {
      ASSERT_EQ(a.marks[i].points.size(), b.marks[i].points.size());
      EXPECT_EQ(std::memcmp(a.marks[i].points.data(), b.marks[i].points.data(),
                            a.marks[i].points.size() * sizeof(MarkPoint)),
                0);
    }
  }
}

TEST(EngineBasics, EveryMarkHasAtLeastTwoPointsAndStaysInTheBBox) {
  const HatchingShape s = square_shape(40, 20, 1, 0.25, 33);
  const EngineResult r = run_shape(s);
  ASSERT_EQ(r.run.status, EngineStatus::ok);
  EXPECT_EQ(r.run.marks, r.marks.size());
  for (const Mark& m : r.marks) {
    EXPECT_GE(m.points.size(), 2u);
    for (const MarkPoint& p : m.points) {
      EXPECT_TRUE(s.bbox.contains({p.x, p.y}));
      EXPECT_GE(p.width, 0);
      EXPECT_LE(p.width, 0.25 + 1e-12);
    }
  }
}

TEST(EngineBasics, StreamlinesTaperToZeroWhereTheyMeet) {
  // A radial (converging) field: lines towards the centre must taper and stop at d_test.
  HatchingShape s = square_shape(60, 30, 2, 0.5, 0);
  set_directions(s, [](Vec2 c) { return tensor_vec({c.x - 30.01, c.y - 30}); });
  const EngineResult r = run_shape(s);
  ASSERT_EQ(r.run.status, EngineStatus::ok);
  std::size_t tapered_tips = 0, partial = 0;
  for (const Mark& m : r.marks) {
    if (m.points.front().width == 0 || m.points.back().width == 0) ++tapered_tips;
    for (const MarkPoint& p : m.points) partial += p.width > 0 && p.width < 0.5 ? 1 : 0;
  }
  EXPECT_GT(tapered_tips, r.marks.size() / 2);
  EXPECT_GT(partial, r.marks.size());  // widths ramp down, not just a zero at the tip
}

TEST(EngineBasics, MarksWithNoWidthAnywhereAreNotEmitted) {
  // Width 0 on the left half (a crosshatch layer the tone does not need there), 0.3 mm on the
  // right: vertical marks on the left would lay no ink (and the planner reads a mark with no
  // width anywhere as "no width data": its spine), so none come out there.
  HatchingShape s = square_shape(40, 8, 1, 0.3, 90);
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols / 2; ++c) s.width.at(c, r) = 0;
  const EngineResult r = run_shape(s);
  ASSERT_EQ(r.run.status, EngineStatus::ok);
  std::size_t right = 0;
  for (const Mark& m : r.marks) {
    double widest = 0;
    for (const MarkPoint& p : m.points) widest = std::max(widest, p.width);
    EXPECT_GT(widest, 0) << "a mark at x = " << m.points.front().x << " has no width";
    right += m.points.front().x > 22 ? 1 : 0;
  }
  EXPECT_GE(right, 15u);  // the inked half is hatched as before
  EXPECT_EQ(r.run.marks, r.marks.size());
}

TEST(EngineBasics, HatchSceneCollectsEveryShapeInOrder) {
  Scene scene;
  scene.shapes.push_back(square_shape(20, 10, 1, 0.2, 0));
  scene.shapes.back().name = "a";
  scene.shapes.push_back(square_shape(20, 10, 1, 0.2, 90));
  scene.shapes.back().name = "b";
  scene.shapes.back().pen = 2;
  HatchStats stats;
  const std::vector<Mark> marks = hatch_scene(scene, {}, &stats);
  ASSERT_FALSE(marks.empty());
  EXPECT_EQ(stats.marks, marks.size());
  EXPECT_EQ(stats.points, total_points(marks));
  EXPECT_GT(stats.arena_bytes, 0u);
  EXPECT_EQ(marks.front().shape, "a");
  EXPECT_EQ(marks.back().shape, "b");
  EXPECT_EQ(marks.back().pen, 2);
  EXPECT_EQ(marks.back().shape_index, 1);
  scene.shapes[1].spacing.values[0] = -1;
  EXPECT_THROW(hatch_scene(scene, {}), std::runtime_error);
}

}  // namespace
}  // namespace burin::test
