// The plane's point and box, shared by every module and by the freestanding engine (no
// containers here). Scene millimetres, origin top-left, y down.
#pragma once
#include <cmath>

namespace burin {

struct Vec2 {
  double x = 0;  // mm
  double y = 0;  // mm
  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr bool operator==(const Vec2&) const = default;
};
constexpr double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
constexpr double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double length(Vec2 a) {
  return std::hypot(a.x, a.y);
}
inline double distance(Vec2 a, Vec2 b) {
  return length(a - b);
}

struct BBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // mm, x0 < x1, y0 < y1
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool contains(Vec2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

}  // namespace burin
