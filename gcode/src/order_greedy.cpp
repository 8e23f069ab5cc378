// Greedy nearest neighbour over a uniform grid holding both ends of every item.
#include <algorithm>
#include <cmath>
#include <limits>

#include "burin/gcode/order.hpp"

namespace burin {
namespace {

class EndGrid {
 public:
  explicit EndGrid(const std::vector<OrderItem>& items) : items_(items) {
    BBox box{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
             std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
    for (const OrderItem& it : items)
      for (Vec2 p : {it.start, it.end}) {
        box.x0 = std::min(box.x0, p.x), box.y0 = std::min(box.y0, p.y);
        box.x1 = std::max(box.x1, p.x), box.y1 = std::max(box.y1, p.y);
      }
    box_ = box;
    // About two ends per cell.
    const double area = std::max(box.width() * box.height(), 1e-6);
    cell_ = std::max(std::sqrt(area / double(std::max<std::size_t>(items.size(), 1))), 1e-3);
    cols_ = std::clamp(int(box.width() / cell_) + 1, 1, 4096);
    rows_ = std::clamp(int(box.height() / cell_) + 1, 1, 4096);
    cell_ = std::max(box.width() / cols_, box.height() / rows_) + 1e-9;
    cells_.assign(std::size_t(cols_) * rows_, {});
    for (std::size_t i = 0; i < items.size(); ++i) {
      cells_[cell_of(items[i].start)].push_back(2 * i);
      cells_[cell_of(items[i].end)].push_back(2 * i + 1);
    }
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

  Vec2 end_point(std::size_t end_id) const {
    const OrderItem& it = items_[end_id / 2];
    return end_id % 2 ? it.end : it.start;
  }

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
      if (used_[id / 2]) {  // drop removed ends so later scans are cheaper
        cell[k] = cell.back();
        cell.pop_back();
        continue;
      }
      const Vec2 d = end_point(id) - q;
      const double d2 = dot(d, d);
      if (d2 < best || (d2 == best && id < end_id)) best = d2, end_id = id, found = true;
      ++k;
    }
  }

  const std::vector<OrderItem>& items_;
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
    const std::size_t item = end_id / 2;
    const bool reversed = end_id % 2 == 1;  // entering at its end
    grid.remove(item);
    order.push_back({item, reversed});
    at = reversed ? items[item].start : items[item].end;
  }
  return order;
}

double travel_length(const std::vector<OrderItem>& items, Vec2 home,
                     const std::vector<OrderStep>& order, bool return_home) {
  double total = 0;
  Vec2 at = home;
  for (const OrderStep& s : order) {
    const OrderItem& it = items[s.item];
    total += distance(at, s.reversed ? it.end : it.start);
    at = s.reversed ? it.start : it.end;
  }
  if (return_home) total += distance(at, home);
  return total;
}

}  // namespace burin
