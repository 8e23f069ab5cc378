// Distance transforms for blend strokes (paper 5.1), in mm between cell centres.
#include <cmath>
#include <limits>
#include <queue>

#include "burin/core/fields.hpp"

namespace burin::core {

std::vector<double> distance_two_pass(int cols, int rows, double cell_w, double cell_h,
                                      const std::vector<std::uint8_t>& seeds) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(seeds.size(), inf);
  for (std::size_t i = 0; i < seeds.size(); ++i)
    if (seeds[i]) d[i] = 0;
  const double diag = std::hypot(cell_w, cell_h);
  auto at = [&](int c, int r) -> double& {
    return d[std::size_t(r) * std::size_t(cols) + std::size_t(c)];
  };
  auto relax = [&](int c, int r, int nc, int nr, double w) {
    if (nc < 0 || nr < 0 || nc >= cols || nr >= rows) return;
    at(c, r) = std::min(at(c, r), at(nc, nr) + w);
  };
  // Forward raster scan takes the already-visited half of the 3x3 mask, backward the other.
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      relax(c, r, c - 1, r, cell_w);
      relax(c, r, c - 1, r - 1, diag);
      relax(c, r, c, r - 1, cell_h);
      relax(c, r, c + 1, r - 1, diag);
    }
  for (int r = rows - 1; r >= 0; --r)
    for (int c = cols - 1; c >= 0; --c) {
      relax(c, r, c + 1, r, cell_w);
      relax(c, r, c + 1, r + 1, diag);
      relax(c, r, c, r + 1, cell_h);
      relax(c, r, c - 1, r + 1, diag);
    }
  return d;
}

std::vector<double> distance_dijkstra(int cols, int rows, double cell_w, double cell_h,
                                      const std::vector<std::uint8_t>& seeds,
                                      const std::vector<std::uint8_t>& dead) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(seeds.size(), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (std::size_t i = 0; i < seeds.size(); ++i)
    if (seeds[i] && !dead[i]) {
      d[i] = 0;
      queue.emplace(0.0, int(i));
    }
  while (!queue.empty()) {
    const auto [di, i] = queue.top();
    queue.pop();
    if (di > d[std::size_t(i)]) continue;
    const int c = i % cols, r = i / cols;
    const int next[4][3] = {{c - 1, r, 0}, {c + 1, r, 0}, {c, r - 1, 1}, {c, r + 1, 1}};
    for (const auto& n : next) {
      if (n[0] < 0 || n[1] < 0 || n[0] >= cols || n[1] >= rows) continue;
      const std::size_t j = std::size_t(n[1]) * std::size_t(cols) + std::size_t(n[0]);
      if (dead[j]) continue;
      const double dj = di + (n[2] ? cell_h : cell_w);
      if (dj < d[j]) {
        d[j] = dj;
        queue.emplace(dj, int(j));
      }
    }
  }
  return d;
}

}  // namespace burin::core
