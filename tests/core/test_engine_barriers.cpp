// Barriers (paper 6.1-6.5): no mark crosses one, fields do not leak across one (Fig. 25),
// occupancy ignores marks behind one (Fig. 23), and secondary seeds fill indeterminate space
// between close barriers (Fig. 27).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "metrics.hpp"
#include "shape_builder.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

Vec2 unit_deg(double degrees) {
  const double a = degrees * std::numbers::pi / 180;
  return {std::cos(a), -std::sin(a)};
}

TEST(EngineBarriers, NoMarkCrossesABarrierInAnySeedingMode) {
  HatchingShape s = square_shape(80, 30, 1.5, 0.3, 0);
  s.barriers = {{{0, 20}, {30, 28}, {80, 22}},
                {{40, 35}, {42, 80}},
                {{10, 70}, {25, 45}, {35, 60}, {30, 75}},
                {{55, 50}, {70, 52}}};
  set_directions(s, [](Vec2 c) { return tensor_vec({c.y - 40 + 0.1, 40 - c.x}); });
  for (Seeding seeding : {Seeding::neighbour, Seeding::grid, Seeding::line}) {
    const EngineResult r = run_shape(s, seeding);
    ASSERT_EQ(r.run.status, EngineStatus::ok);
    ASSERT_GT(r.marks.size(), 50u);
    EXPECT_EQ(barrier_crossings(s, r.marks), 0u) << int(seeding);
    EXPECT_EQ(points_outside_mask(s, r.marks), 0u);
  }
}

TEST(EngineBarriers, TangentsFollowTheFieldAwayFromBarriers) {
  HatchingShape s = square_shape(100, 40, 2, 0.3, 0);
  s.barriers = {{{20, 20}, {45, 40}}, {{60, 70}, {90, 75}}};
  set_directions(s, [](Vec2 c) { return tensor_vec({-(c.y - 50) + 0.01, c.x - 50}); });
  const EngineResult r = run_shape(s);
  ASSERT_EQ(r.run.status, EngineStatus::ok);
  const double agree = tangent_agreement(s, r.marks, 8, 2 * s.cell_w());
  std::printf("vortex tangent agreement within 8 deg: %.4f\n", agree);
  EXPECT_GE(agree, 0.98);
}

// Fig. 25: above the barrier the field says 10 deg, below it 80 deg; the dead row in between
// holds stale values (135 deg). Marks on each side must follow their own side everywhere,
// right up to the barrier.
// The barrier runs through the centres of row 10 (y 50..55), which the DDA marks dead.
constexpr double kBarrierY = 52.5;
HatchingShape two_fields(bool with_barrier) {
  HatchingShape s = square_shape(100, 20, 2, 0.3, 0);
  set_directions(s, [](Vec2 c) {
    if (c.y > 50 && c.y < 55) return tensor_deg(135);
    return c.y < kBarrierY ? tensor_deg(10) : tensor_deg(80);
  });
  if (with_barrier) s.barriers = {{{-1, kBarrierY}, {101, kBarrierY}}};
  return s;
}

double own_side_agreement(const std::vector<Mark>& marks, double degrees) {
  return tangent_agreement_with(
      marks, degrees, [](Vec2 p) { return p.y < kBarrierY ? unit_deg(10) : unit_deg(80); },
      [](Vec2) { return true; });
}

TEST(EngineBarriers, LeakTestMarksFollowTheirOwnSide) {
  for (Seeding seeding : {Seeding::neighbour, Seeding::grid}) {
    const HatchingShape s = two_fields(true);
    const EngineResult r = run_shape(s, seeding);
    ASSERT_EQ(r.run.status, EngineStatus::ok);
    EXPECT_EQ(barrier_crossings(s, r.marks), 0u);
    const double agree = own_side_agreement(r.marks, 3);
    // Control: the same fields without the barrier use the stale and the far-side cells.
    const EngineResult leak = run_shape(two_fields(false), seeding);
    const double control = own_side_agreement(leak.marks, 3);
    std::printf("leak test (%d): own-side agreement within 3 deg %.4f, without barrier %.4f\n",
                int(seeding), agree, control);
    EXPECT_GE(agree, 0.995);
    EXPECT_LT(control, agree - 0.02);
  }
}

// Fig. 23: marks meet a barrier at a glancing angle from both sides. Occupancy points behind
// the barrier must not make them taper: they end (5% short of it) at full width.
TEST(EngineBarriers, MarksBehindABarrierDoNotCauseTapering) {
  HatchingShape s = square_shape(100, 50, 2, 0.4, -30);
  s.barriers = {{{0, 100}, {100, 0}}};
  const EngineResult r = run_shape(s);
  ASSERT_EQ(r.run.status, EngineStatus::ok);
  std::size_t ends = 0, full = 0;
  for (const Mark& m : r.marks)
    for (const MarkPoint* e : {&m.points.front(), &m.points.back()}) {
      const Vec2 p{e->x, e->y};
      if (distance_to_barriers(s, p) > 0.2 || distance_to_mask_edges(s, p) < 2) continue;
      ++ends;
      full += e->width > 0.39 ? 1 : 0;
    }
  std::printf("ends at the barrier: %zu, at full width: %zu\n", ends, full);
  ASSERT_GT(ends, 40u);
  EXPECT_GE(double(full), 0.9 * double(ends));
}

// Fig. 27: barriers closer than a cell leave space where every surrounding cell is dead or
// hidden (indeterminate); primary seeds are discarded there. Here a funnel lets one mark in
// through a 2 mm mouth; inside, the channel widens to 10 mm, and only secondary seeds (carrying
// their parent's data) can start the marks that fill it.
HatchingShape funnel() {
  HatchingShape s = square_shape(100, 10, 1.8, 0.3, 0);
  s.barriers = {{{30, 44}, {60, 40}, {101, 40}}, {{30, 46}, {60, 50}, {101, 50}}};
  return s;
}

TEST(EngineBarriers, SecondarySeedsFillIndeterminateSpace) {
  const HatchingShape s = funnel();
  for (Seeding seeding : {Seeding::grid, Seeding::neighbour}) {
    const EngineResult r = run_shape(s, seeding);
    ASSERT_EQ(r.run.status, EngineStatus::ok);
    EXPECT_GT(r.run.secondary_streamlines, 0u) << int(seeding);
    // Marks crossing x = 85 inside the channel: about 10 mm / 1.8 mm of them.
    std::size_t crossing = 0;
    for (const Mark& m : r.marks)
      for (std::size_t i = 1; i < m.points.size(); ++i) {
        const MarkPoint &a = m.points[i - 1], &b = m.points[i];
        if ((a.x - 85) * (b.x - 85) <= 0 && a.y > 40 && a.y < 50) ++crossing;
      }
    std::printf("funnel (%d): %zu secondary streamlines, %zu marks across the channel\n",
                int(seeding), r.run.secondary_streamlines, crossing);
    EXPECT_GE(crossing, 4u);
    EXPECT_EQ(barrier_crossings(s, r.marks), 0u);
  }
}

}  // namespace
}  // namespace burin::test
