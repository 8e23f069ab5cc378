// Greedy nearest neighbour over a uniform grid holding every entry point of every item: both
// ends of an open item, every point of a closed one.
#include <algorithm>
#include <cmath>
#include <limits>

#include "burin/gcode/order.hpp"

namespace burin::gcode {
namespace {

// One place the pen may enter an item: `code` 0 = start (drawn forward), 1 = end (reversed),
// k >= 2 = closed item's point k - 2.
struct Entry {
  Vec2 at;  // mm
  std::size_t item, code;
};

class EndGrid {
 public:
  explicit EndGrid(const std::vector<OrderItem>& items) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (items[i].loop.empty()) {
        entries_.push_back({items[i].start, i, 0});
        entries_.push_back({items[i].end, i, 1});
      }
      for (std::size_t k = 0; k < items[i].loop.size(); ++k)
        entries_.push_back({items[i].loop[k], i, k + 2});
    }
    BBox box{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
             std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
    for (const Entry& e : entries_) {
      box.x0 = std::min(box.x0, e.at.x), box.y0 = std::min(box.y0, e.at.y);
      box.x1 = std::max(box.x1, e.at.x), box.y1 = std::max(box.y1, e.at.y);
    }
    box_ = box;
    // About one entry per cell.
    const double area = std::max(box.width() * box.height(), 1e-6);
    cell_ = std::max(std::sqrt(area / double(std::max<std::size_t>(entries_.size(), 1))), 1e-3);
    cols_ = std::clamp(int(box.width() / cell_) + 1, 1, 4096);
    rows_ = std::clamp(int(box.height() / cell_) + 1, 1, 4096);
    cell_ = std::max(box.width() / cols_, box.height() / rows_) + 1e-9;
    cells_.assign(std::size_t(cols_) * rows_, {});
    for (std::size_t id = 0; id < entries_.size(); ++id)
      cells_[cell_of(entries_[id].at)].push_back(id);
    used_.assign(items.size(), false);
  }

  void remove(std::size_t item) { used_[item] = true; }

  // Nearest unused end; ties go to the lowest end id (deterministic).
  bool nearest(Vec2 q, std::size_t& end_id) {
    const int qc = std::clamp(int((q.x - box_.x0) / cell_), 0, cols_ - 1);
    const int qr = std::clamp(int((q.y - box_.y0) / cell_), 0, rows_ - 1);
    double best = std::numeric_limits<double>::max();
    bool found = false;
    const int max_ring = std::max(cols_, rows_);
    for (int ring = 0; ring <= max_ring; ++ring) {
      for (int r = qr - ring; r <= qr + ring; ++r) {
        if (r < 0 || r >= rows_) continue;
        const bool edge_row = r == qr - ring || r == qr + ring;
        for (int c = qc - ring; c <= qc + ring; c += edge_row ? 1 : 2 * ring) {
          if (c >= 0 && c < cols_) scan(cells_[std::size_t(r) * cols_ + c], q, best, end_id, found);
          if (ring == 0) break;
        }
      }
      // Ends in rings beyond this one are at least ring * cell_ away from q.
      if (found && std::sqrt(best) <= ring * cell_) break;
    }
    return found;
  }

  const Entry& entry(std::size_t id) const { return entries_[id]; }

 private:
  std::size_t cell_of(Vec2 p) const {
    const int c = std::clamp(int((p.x - box_.x0) / cell_), 0, cols_ - 1);
    const int r = std::clamp(int((p.y - box_.y0) / cell_), 0, rows_ - 1);
    return std::size_t(r) * cols_ + c;
  }
  void scan(std::vector<std::size_t>& cell, Vec2 q, double& best, std::size_t& end_id,
            bool& found) {
    for (std::size_t k = 0; k < cell.size();) {
      const std::size_t id = cell[k];
      if (used_[entries_[id].item]) {  // drop removed ends so later scans are cheaper
        cell[k] = cell.back();
        cell.pop_back();
        continue;
      }
      const Vec2 d = entries_[id].at - q;
      const double d2 = dot(d, d);
      if (d2 < best || (d2 == best && id < end_id)) best = d2, end_id = id, found = true;
      ++k;
    }
  }

  std::vector<Entry> entries_;
  BBox box_;
  double cell_ = 1;
  int cols_ = 1, rows_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
  std::vector<bool> used_;
};

}  // namespace

std::vector<OrderStep> order_greedy(const std::vector<OrderItem>& items, Vec2 home) {
  std::vector<OrderStep> order;
  order.reserve(items.size());
  if (items.empty()) return order;
  EndGrid grid(items);
  Vec2 at = home;
  for (std::size_t n = 0; n < items.size(); ++n) {
    std::size_t end_id = 0;
    if (!grid.nearest(at, end_id)) break;
    const Entry& e = grid.entry(end_id);
    grid.remove(e.item);
    OrderStep step{e.item, e.code == 1, e.code >= 2 ? e.code - 2 : 0};
    order.push_back(step);
    at = exit_point(items[e.item], step);
  }
  return order;
}

Vec2 entry_point(const OrderItem& item, const OrderStep& step) {
  if (!item.loop.empty()) return item.loop[step.entry];
  return step.reversed ? item.end : item.start;
}
Vec2 exit_point(const OrderItem& item, const OrderStep& step) {
  if (!item.loop.empty()) return item.loop[step.entry];
  return step.reversed ? item.start : item.end;
}

double travel_length(const std::vector<OrderItem>& items, Vec2 home,
                     const std::vector<OrderStep>& order, bool return_home) {
  double total = 0;
  Vec2 at = home;
  for (const OrderStep& s : order) {
    total += distance(at, entry_point(items[s.item], s));
    at = exit_point(items[s.item], s);
  }
  if (return_home) total += distance(at, home);
  return total;
}

}  // namespace burin::gcode
