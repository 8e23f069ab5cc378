#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "burin/gcode/order.hpp"
#include "random_paths.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

void expect_permutation(const std::vector<OrderStep>& order, std::size_t n) {
  std::vector<int> seen(n, 0);
  ASSERT_EQ(order.size(), n);
  for (const OrderStep& s : order) {
    ASSERT_LT(s.item, n);
    ++seen[s.item];
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
}

TEST(Order, GreedyVisitsEveryItemOnceAndTakesTheNearestEnd) {
  // Three segments on a line: greedy from the origin must walk them left to right, reversing
  // the one whose end is nearer.
  const std::vector<OrderItem> items{{{20, 0}, {30, 0}}, {{2, 0}, {1, 0}}, {{10, 0}, {5, 0}}};
  const auto order = order_greedy(items, {0, 0});
  expect_permutation(order, 3);
  EXPECT_EQ(order[0].item, 1u);
  EXPECT_TRUE(order[0].reversed);
  EXPECT_EQ(order[1].item, 2u);
  EXPECT_TRUE(order[1].reversed);
  EXPECT_EQ(order[2].item, 0u);
  EXPECT_FALSE(order[2].reversed);
  EXPECT_DOUBLE_EQ(travel_length(items, {0, 0}, order, false), 1 + 3 + 10);
}

// Greedy then the improvement on random segments: improved / greedy pen-up, checked for a
// permutation and no time cap.
double improved_ratio(const std::vector<OrderItem>& items, ImproveReport& report) {
  const auto greedy = order_greedy(items, {0, 0});
  const auto better = improve_order(items, {0, 0}, greedy, ImproveOptions{}, &report);
  expect_permutation(better, items.size());
  EXPECT_FALSE(report.time_capped);
  return travel_length(items, {0, 0}, better) / travel_length(items, {0, 0}, greedy);
}

TEST(Order, ImprovementShortensRandomSegmentsWellBelowGreedy) {
  ImproveReport report;
  EXPECT_LT(improved_ratio(test::random_segments(3000, 200, 280, 3, 7), report), 0.9);
  EXPECT_GT(report.two_opt_moves + report.or_opt_moves, 0u);
}

// The target on short random marks: at most 0.8x greedy's pen-up at 10k marks.
TEST(Order, TenThousandShortRandomMarksAtMost80PercentOfGreedy) {
  ImproveReport report;
  EXPECT_LE(improved_ratio(test::random_segments(10000, 200, 287, 3, 42), report), 0.8);
}

TEST(Order, ImprovementIsDeterministic) {
  const auto items = test::random_segments(1500, 100, 100, 5, 11);
  const auto greedy = order_greedy(items, {0, 0});
  const auto a = improve_order(items, {0, 0}, greedy, ImproveOptions{});
  const auto b = improve_order(items, {0, 0}, greedy, ImproveOptions{});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].item, b[i].item);
    EXPECT_EQ(a[i].reversed, b[i].reversed);
  }
}

TEST(Order, ImprovementNeverLengthensAnyInput) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto items = test::random_segments(5 + seed * 13, 50, 50, 20, seed);
    const auto greedy = order_greedy(items, {0, 0});
    const auto better = improve_order(items, {0, 0}, greedy, ImproveOptions{});
    expect_permutation(better, items.size());
    EXPECT_LE(travel_length(items, {0, 0}, better), travel_length(items, {0, 0}, greedy) + 1e-6)
        << "seed " << seed;
  }
}

// A ring of n points of radius r around c, starting at angle phase.
std::vector<Vec2> ring(Vec2 c, double r, int n, double phase) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 6.283185307179586 * i / n;
    out.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return out;
}

TEST(Order, ALoopIsEnteredAtItsPointNearestThePenAndLeftFromThere) {
  std::vector<OrderItem> items(1);
  items[0].loop = ring({50, 50}, 10, 36, 0.3);
  const auto order = order_greedy(items, {0, 0});
  ASSERT_EQ(order.size(), 1u);
  std::size_t nearest = 0;
  for (std::size_t k = 0; k < items[0].loop.size(); ++k)
    if (distance(items[0].loop[k], {0, 0}) < distance(items[0].loop[nearest], {0, 0})) nearest = k;
  EXPECT_EQ(order[0].entry, nearest);
  EXPECT_EQ(entry_point(items[0], order[0]), exit_point(items[0], order[0]));
  EXPECT_DOUBLE_EQ(travel_length(items, {0, 0}, order),
                   2 * distance({0, 0}, items[0].loop[nearest]));
}

// Property: on random mixes of open segments and loops, the improvement plus loop rotation
// never lengthens greedy's tour, visits every item once and keeps entries valid.
TEST(Order, LoopsAndSegmentsNeverLongerThanGreedy) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    auto items = test::random_segments(40 + seed * 17, 120, 120, 15, seed);
    test::Lcg rng(seed + 100);
    for (std::size_t i = 0; i < items.size(); i += 3)
      items[i].loop = ring(items[i].start, 1 + 5 * rng.uniform(), 8 + int(20 * rng.uniform()),
                           6.28 * rng.uniform());
    const auto greedy = order_greedy(items, {0, 0});
    auto better = improve_order(items, {0, 0}, greedy, ImproveOptions{});
    const double before_rotation = travel_length(items, {0, 0}, better);
    rotate_loops(items, {0, 0}, better);
    expect_permutation(better, items.size());
    for (const OrderStep& s : better) {
      if (!items[s.item].loop.empty()) {
        ASSERT_LT(s.entry, items[s.item].loop.size());
      }
    }
    const double b = travel_length(items, {0, 0}, better);
    EXPECT_LE(b, before_rotation + 1e-9) << "seed " << seed;
    EXPECT_LE(b, travel_length(items, {0, 0}, greedy) + 1e-6) << "seed " << seed;
  }
}

}  // namespace
}  // namespace burin::gcode
