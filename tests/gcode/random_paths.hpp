// Deterministic synthetic inputs shared by the gcode tests (no engine needed).
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "burin/core/mark.hpp"
#include "burin/gcode/order.hpp"

namespace burin::test {

using namespace burin::gcode;  // fixtures of the planner's tests

// Small linear congruential generator: same sequence on every platform.
struct Lcg {
  std::uint64_t state;
  explicit Lcg(std::uint64_t seed) : state(seed * 2862933555777941757ULL + 3037000493ULL) {}
  double uniform() {  // [0, 1)
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) * (1.0 / 9007199254740992.0);
  }
};

// n random segments of length up to max_len inside a w x h mm box.
inline std::vector<OrderItem> random_segments(std::size_t n, double w, double h, double max_len,
                                              std::uint64_t seed) {
  Lcg rng(seed);
  std::vector<OrderItem> items;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a{rng.uniform() * w, rng.uniform() * h};
    const double angle = rng.uniform() * 6.283185307179586, len = rng.uniform() * max_len;
    Vec2 b{a.x + std::cos(angle) * len, a.y + std::sin(angle) * len};
    b.x = std::fmin(std::fmax(b.x, 0), w), b.y = std::fmin(std::fmax(b.y, 0), h);
    items.push_back({a, b});
  }
  return items;
}

// A tapered mark: straight or bent spine, width rising from 0 to w_max and back to 0
// (plateau > 1 flattens the middle: w = w_max * min(1, plateau * sin(pi t))).
inline core::Mark tapered_mark(Vec2 from, Vec2 to, double w_max, int points, double bend = 0,
                               double plateau = 1) {
  core::Mark m;
  const Vec2 d = to - from;
  const Vec2 normal{-d.y / length(d), d.x / length(d)};
  for (int i = 0; i < points; ++i) {
    const double t = double(i) / (points - 1);
    const Vec2 p = from + d * t + normal * (bend * std::sin(3.141592653589793 * t));
    const double w = w_max * std::fmin(1.0, plateau * std::sin(3.141592653589793 * t));
    m.points.push_back({p.x, p.y, w});
  }
  return m;
}

}  // namespace burin::test
