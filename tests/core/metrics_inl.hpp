// Template part of metrics.hpp.
#pragma once
#include <cmath>
#include <numbers>

namespace burin::test {

template <class Dir, class Keep>
double tangent_agreement_with(const std::vector<core::Mark>& marks, double degrees, Dir dir,
                              Keep keep) {
  const double limit = std::cos(degrees * std::numbers::pi / 180);
  std::size_t n = 0, good = 0;
  for (const core::Mark& m : marks)
    for (std::size_t i = 1; i < m.points.size(); ++i) {
      const Vec2 a{m.points[i - 1].x, m.points[i - 1].y}, b{m.points[i].x, m.points[i].y};
      const double len = distance(a, b);
      if (len < 1e-6) continue;
      const Vec2 mid = (a + b) * 0.5;
      if (!keep(mid)) continue;
      const Vec2 f = dir(mid);
      ++n;
      if (std::fabs(dot(b - a, f)) / len >= limit) ++good;
    }
  return n == 0 ? 1.0 : double(good) / double(n);
}

}  // namespace burin::test
