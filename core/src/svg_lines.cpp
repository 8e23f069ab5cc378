// Dashing and cutting pen lines. Plain segment maths (no CGAL): a stroke meets few outline
// edges, and each curve's bounding box rules most of them out.
#include "svg_lines.hpp"

#include <algorithm>
#include <cmath>

namespace burin::core::svg {

namespace {

struct CurveBox {
  const Polyline* curve;
  BBox box;
};

std::vector<CurveBox> boxes(const std::vector<Polyline>& curves) {
  std::vector<CurveBox> out;
  for (const Polyline& c : curves) {
    if (c.empty()) continue;
    BBox b{c[0].x, c[0].y, c[0].x, c[0].y};
    for (Vec2 p : c) {
      b.x0 = std::min(b.x0, p.x), b.y0 = std::min(b.y0, p.y);
      b.x1 = std::max(b.x1, p.x), b.y1 = std::max(b.y1, p.y);
    }
    out.push_back({&c, b});
  }
  return out;
}

bool crosses_ray(Vec2 p, Vec2 a, Vec2 b) {
  if ((a.y > p.y) == (b.y > p.y)) return false;
  return p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
}

bool inside(Vec2 p, const std::vector<CurveBox>& cs) {
  bool in = false;
  for (const CurveBox& c : cs) {
    if (p.y < c.box.y0 || p.y > c.box.y1 || p.x > c.box.x1) continue;
    const Polyline& k = *c.curve;
    for (std::size_t i = 0, j = k.size() - 1; i < k.size(); j = i++)
      if (crosses_ray(p, k[j], k[i])) in = !in;
  }
  return in;
}

// Parameters in (0, 1) where segment a-b crosses an edge of the curves.
void crossings(Vec2 a, Vec2 b, const std::vector<CurveBox>& cs, std::vector<double>& ts) {
  const BBox s{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
  const Vec2 d = b - a;
  for (const CurveBox& c : cs) {
    if (s.x1 < c.box.x0 || s.x0 > c.box.x1 || s.y1 < c.box.y0 || s.y0 > c.box.y1) continue;
    const Polyline& k = *c.curve;
    for (std::size_t i = 0, j = k.size() - 1; i < k.size(); j = i++) {
      const Vec2 e = k[i] - k[j];
      const double den = cross(d, e);
      if (den == 0) continue;
      const double t = cross(k[j] - a, e) / den, u = cross(k[j] - a, d) / den;
      if (t > 0 && t < 1 && u >= 0 && u <= 1) ts.push_back(t);
    }
  }
}

}  // namespace

bool inside_region(Vec2 p, const std::vector<Polyline>& curves) {
  return inside(p, boxes(curves));
}

std::vector<Polyline> dash_line(const Polyline& line, const std::vector<double>& pattern,
                                double offset) {
  if (pattern.empty() || line.size() < 2) return {line};
  double period = 0;
  for (double v : pattern) period += v;
  // Where in the pattern the line starts.
  double at = std::fmod(offset, period);
  if (at < 0) at += period;
  std::size_t k = 0;
  while (at >= pattern[k]) at -= pattern[k], k = (k + 1) % pattern.size();
  double left = pattern[k] - at;  // of the current dash or gap
  bool on = k % 2 == 0;
  std::vector<Polyline> out;
  Polyline cur;
  if (on) cur.push_back(line[0]);
  for (std::size_t i = 1; i < line.size(); ++i) {
    Vec2 a = line[i - 1];
    const Vec2 b = line[i];
    double seg = distance(a, b);
    while (seg > left) {
      const Vec2 p = a + (b - a) * (left / seg);
      if (on) {
        cur.push_back(p);
        out.push_back(std::move(cur));
        cur.clear();
      } else {
        cur = {p};
      }
      seg -= left;
      a = p;
      k = (k + 1) % pattern.size();
      left = pattern[k];
      on = !on;
      if (out.size() > 1000000) return out;  // a 1e-9 mm dash on a long line: enough
    }
    left -= seg;
    if (on) cur.push_back(b);
  }
  if (on && cur.size() >= 2) out.push_back(std::move(cur));
  // A dash of no length (the pattern ending a gap exactly where the line ends, to rounding):
  // SVG paints nothing there with butt caps, and a pen would put a dot.
  std::erase_if(out, [](const Polyline& p) {
    double length = 0;
    for (std::size_t i = 1; i < p.size(); ++i) length += distance(p[i - 1], p[i]);
    return p.size() < 2 || !(length > 1e-9);
  });
  return out;
}

std::vector<Polyline> cut_line(const Polyline& line, const std::vector<Polyline>& curves,
                               bool keep_inside) {
  const std::vector<CurveBox> cs = boxes(curves);
  std::vector<Polyline> out;
  Polyline cur;
  auto flush = [&] {
    if (cur.size() >= 2) out.push_back(cur);
    cur.clear();
  };
  std::vector<double> ts;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vec2 a = line[i - 1], b = line[i];
    ts.assign({0.0, 1.0});
    crossings(a, b, cs, ts);
    std::sort(ts.begin(), ts.end());
    for (std::size_t k = 1; k < ts.size(); ++k) {
      if (ts[k] - ts[k - 1] <= 0) continue;
      const Vec2 p = a + (b - a) * ts[k - 1], q = a + (b - a) * ts[k];
      if (inside((p + q) * 0.5, cs) == keep_inside) {
        if (cur.empty() || !(cur.back() == p)) {
          flush();
          cur.push_back(p);
        }
        cur.push_back(q);
      } else {
        flush();
      }
    }
  }
  flush();
  return out;
}

}  // namespace burin::core::svg
