// The occupancy grid against brute force: random streamlines inserted point by point (runs
// merging and splitting at cells), some rolled back, then DISTTONEARESTSTREAMLINE and
// ATLEASTTHISFARAWAY compared exactly with a scan of every live point, including the self-gap
// rule and witnesses. Also the host's ArenaBuffer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "burin/core/arena_buffer.hpp"
#include "engine/occupancy.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

struct Stored {
  Vec2 p;
  std::int32_t line, index;
};

// The reference: the same clamped answer from every live point.
double brute_distance(const std::vector<Stored>& live, Vec2 p, double dmin, double dmax,
                      std::int32_t self_line, std::int32_t self_index, std::int32_t gap) {
  double best2 = dmax * dmax;
  bool found = false;
  for (const Stored& s : live) {
    if (s.line == self_line && std::abs(s.index - self_index) < gap) continue;
    const double dx = s.p.x - p.x, dy = s.p.y - p.y, d2 = dx * dx + dy * dy;
    if (d2 <= dmin * dmin) return dmin;
    if (d2 < best2) {
      best2 = d2;
      found = true;
    }
  }
  return found ? std::sqrt(best2) : dmax;
}

TEST(EngineOccupancy, MatchesBruteForceThroughInsertsAndRollBacks) {
  constexpr double kSize = 60, kSpacing = 2;
  constexpr std::size_t kCapacity = 20000;
  engine::Occupancy occ;
  occ.set_geometry(0, 0, kSize, kSize, kSpacing);
  engine::Carver measure(nullptr, 0);
  occ.carve(measure, kCapacity, kCapacity);
  ArenaBuffer memory(measure.used());
  engine::Carver carver(memory.data(), memory.size());
  occ.carve(carver, kCapacity, kCapacity);
  ASSERT_FALSE(carver.overflowed());
  occ.clear();

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Stored> live;
  int queries = 0, rolled_back = 0;
  for (std::int32_t line = 0; line < 120; ++line) {
    const std::size_t mark = occ.size();
    // A wandering streamline, forward from a seed then backward, as the tracer inserts them;
    // some loop tightly so they revisit their own cells.
    Vec2 p{unit(rng) * kSize, unit(rng) * kSize};
    const double turn = unit(rng) < 0.2 ? 0.5 : 0.05;
    for (int sign = 1; sign >= -1; sign -= 2) {
      double heading = unit(rng) * 6.283;
      Vec2 q = p;
      for (std::int32_t k = sign > 0 ? 0 : 1; k < 60; ++k) {
        heading += (unit(rng) - 0.5) * turn * 2;
        q = {std::clamp(q.x + 0.4 * std::cos(heading), 0.0, kSize),
             std::clamp(q.y + 0.4 * std::sin(heading), 0.0, kSize)};
        ASSERT_TRUE(occ.insert(q, line, sign * k));
        live.push_back({q, line, sign * k});
        if (k % 7 == 0) {  // query as the tracer does: near the tip, skipping its own recent points
          const Vec2 at{q.x + (unit(rng) - 0.5), q.y + (unit(rng) - 0.5)};
          const double dmax = 0.5 + unit(rng) * 6;  // up to four rings of cells
          const std::int32_t gap = 1 + static_cast<std::int32_t>(unit(rng) * 20);
          EXPECT_EQ(occ.distance(at, 0, dmax, line, sign * k, gap, nullptr),
                    brute_distance(live, at, 0, dmax, line, sign * k, gap));
          ++queries;
        }
      }
    }
    if (unit(rng) < 0.3) {  // rejected: the newest points go, runs and all
      occ.roll_back_to(mark);
      live.resize(mark);
      ++rolled_back;
    }
    ASSERT_EQ(occ.size(), live.size());
    // Seed tests against everything stored, with the witness they give on a rejection.
    for (int n = 0; n < 20; ++n) {
      const Vec2 at{unit(rng) * kSize, unit(rng) * kSize};
      const double dmin = 0.2 + unit(rng) * 4;
      const double r = engine::Occupancy::at_least_radius(dmin);
      const double expected = brute_distance(live, at, r, dmin, -1, 0, 0);
      Vec2 witness{-1, -1};
      const bool far = occ.at_least(at, dmin, nullptr, &witness);
      ASSERT_EQ(far, expected >= dmin);
      if (!far) {
        const double dx = witness.x - at.x, dy = witness.y - at.y;
        EXPECT_LT(std::sqrt(dx * dx + dy * dy), dmin);
        bool stored = false;
        for (const Stored& s : live) stored = stored || (s.p.x == witness.x && s.p.y == witness.y);
        EXPECT_TRUE(stored) << "the witness must be a live point";
      }
      ++queries;
    }
  }
  EXPECT_GT(rolled_back, 10);
  EXPECT_GT(queries, 3000);
}

TEST(EngineOccupancy, ArenaBufferGivesWritableMemoryOfEverySize) {
  for (std::size_t bytes : {std::size_t(0), std::size_t(100), std::size_t(3) << 20}) {
    ArenaBuffer a(bytes);
    ASSERT_NE(a.data(), nullptr);
    EXPECT_EQ(a.size(), bytes);
    if (bytes > 0) {
      std::memset(a.data(), 0xab, bytes);
      EXPECT_EQ(static_cast<unsigned char*>(a.data())[bytes - 1], 0xab);
    }
    ArenaBuffer moved(std::move(a));
    EXPECT_EQ(a.data(), nullptr);
    EXPECT_EQ(moved.size(), bytes);
  }
}

}  // namespace
}  // namespace burin::test
