// Ordering pen paths to shorten pen-up travel: greedy nearest neighbour over a uniform grid of
// both ends, then 2-opt and Or-opt (segments of 1..3 items, either direction) on neighbour
// lists (nanoflann k-d tree), with don't-look bits. Items may be drawn reversed. A closed item
// (a loop) may be entered at any of its points and is left from the same point: greedy sees
// every point, and after the improvement each loop's entry is chosen again between its
// neighbours (rotate_loops).
//
// Determinism: the improvement pass stops on a work budget (candidate evaluations plus items
// moved by reversals, scaled to the number of items), so the same input gives the same order
// on any machine. The clock cap
// (max_seconds) is only a safety net; report->time_capped says when it fired.
#pragma once
#include <cstddef>
#include <vector>

#include "burin/base/geometry.hpp"

namespace burin::gcode {

struct OrderItem {
  Vec2 start, end;  // mm; drawn start -> end, or end -> start when reversed
  // Closed item: the points (mm) where the pen may enter it, leaving from the same point;
  // start and end are then unused. Empty for an open item.
  std::vector<Vec2> loop = {};
};
struct OrderStep {
  std::size_t item = 0;
  bool reversed = false;
  std::size_t entry = 0;  // closed items: index into OrderItem::loop where the pen enters
};

// Where the pen enters / leaves the item of a step.
Vec2 entry_point(const OrderItem& item, const OrderStep& step);
Vec2 exit_point(const OrderItem& item, const OrderStep& step);

struct ImproveOptions {
  double max_seconds = 4.0;                // s of CPU time (this thread), safety cap
  std::size_t evaluations_per_item = 500;  // work budget = this x items
  int neighbours = 8;                      // candidate endpoints per endpoint
  std::size_t max_reversal = 0;  // items one move may reverse; 0 = auto (any up to 20k items,
                                 // else 30 sqrt(n)): long reversals dominate big tours
};
struct ImproveReport {
  std::size_t two_opt_moves = 0, or_opt_moves = 0, evaluations = 0;
  std::size_t work = 0;  // units spent of the budget (evaluations + items moved)
  bool budget_exhausted = false, time_capped = false;
};

// Tour from `home` visiting every item once (the pen returns home at the end).
std::vector<OrderStep> order_greedy(const std::vector<OrderItem>& items, Vec2 home);
std::vector<OrderStep> improve_order(const std::vector<OrderItem>& items, Vec2 home,
                                     std::vector<OrderStep> order, const ImproveOptions& options,
                                     ImproveReport* report = nullptr);

// Re-chooses the entry of every closed item, in tour order, as the point closest to both
// neighbours (sum of the hop in and the hop out); never lengthens the tour.
void rotate_loops(const std::vector<OrderItem>& items, Vec2 home, std::vector<OrderStep>& order);

// Pen-up travel of an order: home -> first, between items, last -> home (when return_home).
double travel_length(const std::vector<OrderItem>& items, Vec2 home,
                     const std::vector<OrderStep>& order, bool return_home = true);

}  // namespace burin::gcode
