#include "metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {

namespace {

struct Seg {
  Vec2 a, b;
  std::size_t owner;
};

double point_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * t);
}

bool segments_cross(Vec2 p, Vec2 q, Vec2 a, Vec2 b) {
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p);
  const double d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Bucketed segments of all marks, for nearest-mark queries.
class MarkIndex {
 public:
  MarkIndex(const std::vector<Mark>& marks, double cell) : cell_(cell) {
    for (std::size_t m = 0; m < marks.size(); ++m) {
      const auto& pts = marks[m].points;
      for (std::size_t i = 0; i + 1 < pts.size() || (pts.size() == 1 && i == 0); ++i) {
        const Vec2 a{pts[i].x, pts[i].y};
        const Vec2 b = pts.size() == 1 ? a : Vec2{pts[i + 1].x, pts[i + 1].y};
        segs_.push_back({a, b, m});
        x0_ = std::min({x0_, a.x, b.x});
        y0_ = std::min({y0_, a.y, b.y});
        x1_ = std::max({x1_, a.x, b.x});
        y1_ = std::max({y1_, a.y, b.y});
      }
    }
    if (segs_.empty()) return;
    cols_ = std::max(1, int((x1_ - x0_) / cell_) + 1);
    rows_ = std::max(1, int((y1_ - y0_) / cell_) + 1);
    bins_.resize(std::size_t(cols_) * std::size_t(rows_));
    for (std::size_t i = 0; i < segs_.size(); ++i) {
      const Seg& s = segs_[i];
      const int c0 = col(std::min(s.a.x, s.b.x)), c1 = col(std::max(s.a.x, s.b.x));
      const int r0 = row(std::min(s.a.y, s.b.y)), r1 = row(std::max(s.a.y, s.b.y));
      for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c)
          bins_[std::size_t(r) * std::size_t(cols_) + std::size_t(c)].push_back(i);
    }
  }
  // Distance to the nearest segment not owned by `skip` (SIZE_MAX: none skipped), at most `cap`.
  double nearest(Vec2 p, double cap, std::size_t skip) const {
    double best = cap;
    if (segs_.empty()) return best;
    const int c0 = col(p.x - cap), c1 = col(p.x + cap), r0 = row(p.y - cap), r1 = row(p.y + cap);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        for (std::size_t i : bins_[std::size_t(r) * std::size_t(cols_) + std::size_t(c)]) {
          if (segs_[i].owner == skip) continue;
          best = std::min(best, point_segment(p, segs_[i].a, segs_[i].b));
        }
    return best;
  }

 private:
  int col(double x) const { return std::clamp(int(std::floor((x - x0_) / cell_)), 0, cols_ - 1); }
  int row(double y) const { return std::clamp(int(std::floor((y - y0_) / cell_)), 0, rows_ - 1); }
  double cell_;
  double x0_ = 1e300, y0_ = 1e300, x1_ = -1e300, y1_ = -1e300;
  int cols_ = 1, rows_ = 1;
  std::vector<Seg> segs_;
  std::vector<std::vector<std::size_t>> bins_;
};

template <class Get>
auto bilinear(const HatchingShape& s, Vec2 p, Get get) {
  const double u = std::clamp((p.x - s.bbox.x0) / s.cell_w() - 0.5, 0.0, s.cols - 1.0);
  const double v = std::clamp((p.y - s.bbox.y0) / s.cell_h() - 0.5, 0.0, s.rows - 1.0);
  const int i = std::min(int(u), s.cols - 2 < 0 ? 0 : s.cols - 2);
  const int j = std::min(int(v), s.rows - 2 < 0 ? 0 : s.rows - 2);
  const int i1 = std::min(i + 1, s.cols - 1), j1 = std::min(j + 1, s.rows - 1);
  const double fx = u - i, fy = v - j;
  return get(i, j) * ((1 - fx) * (1 - fy)) + get(i1, j) * (fx * (1 - fy)) +
         get(i, j1) * ((1 - fx) * fy) + get(i1, j1) * (fx * fy);
}

double min_spacing(const HatchingShape& s) {
  return *std::min_element(s.spacing.values.begin(), s.spacing.values.end());
}

}  // namespace

double field_spacing(const HatchingShape& s, Vec2 p) {
  return bilinear(s, p, [&](int c, int r) { return s.spacing.at(c, r); });
}

Vec2 field_direction(const HatchingShape& s, Vec2 p) {
  const double xx = bilinear(s, p, [&](int c, int r) { return s.direction.at(c, r).xx; });
  const double xy = bilinear(s, p, [&](int c, int r) { return s.direction.at(c, r).xy; });
  const double yy = bilinear(s, p, [&](int c, int r) { return s.direction.at(c, r).yy; });
  const double angle = 0.5 * std::atan2(2 * xy, xx - yy);
  return {std::cos(angle), std::sin(angle)};
}

bool inside_mask(const HatchingShape& s, Vec2 p) {
  if (s.mask.empty()) return s.bbox.contains(p);
  bool in = false;
  for (const Polyline& c : s.mask)
    for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++)
      if ((c[i].y > p.y) != (c[j].y > p.y) &&
          p.x < c[j].x + (p.y - c[j].y) * (c[i].x - c[j].x) / (c[i].y - c[j].y))
        in = !in;
  return in;
}

double distance_to_mask_edges(const HatchingShape& s, Vec2 p) {
  double best = std::numeric_limits<double>::max();
  for (const Polyline& c : s.mask)
    for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++)
      best = std::min(best, point_segment(p, c[j], c[i]));
  return best;
}

double distance_to_barriers(const HatchingShape& s, Vec2 p) {
  double best = 1e300;
  for (const Polyline& b : s.barriers)
    for (std::size_t i = 1; i < b.size(); ++i)
      best = std::min(best, point_segment(p, b[i - 1], b[i]));
  return best;
}

SpacingStats spacing_ratio(const HatchingShape& s, const std::vector<Mark>& marks) {
  return spacing_ratio(s, marks, [](Vec2) { return true; });
}

SpacingStats spacing_ratio(const HatchingShape& s, const std::vector<Mark>& marks,
                           const std::function<bool(Vec2)>& keep) {
  const double cell = std::max(min_spacing(s), 0.1);
  const MarkIndex index(marks, cell);
  std::vector<double> ratios;
  for (std::size_t m = 0; m < marks.size(); ++m)
    for (const MarkPoint& mp : marks[m].points) {
      const Vec2 p{mp.x, mp.y};
      const double dsep = field_spacing(s, p);
      if (distance_to_mask_edges(s, p) <= dsep || distance_to_barriers(s, p) <= dsep) continue;
      if (!keep(p)) continue;
      ratios.push_back(index.nearest(p, 3 * dsep, m) / dsep);
    }
  SpacingStats st;
  st.samples = ratios.size();
  if (ratios.empty()) return st;
  double sum = 0, sum2 = 0;
  for (double r : ratios) {
    sum += r;
    sum2 += r * r;
  }
  st.mean = sum / double(ratios.size());
  st.cv = std::sqrt(std::max(0.0, sum2 / double(ratios.size()) - st.mean * st.mean)) / st.mean;
  std::sort(ratios.begin(), ratios.end());
  st.p5 = ratios[std::size_t(0.05 * double(ratios.size() - 1))];
  st.p95 = ratios[std::size_t(0.95 * double(ratios.size() - 1))];
  return st;
}

double cavity_fraction(const HatchingShape& s, const std::vector<Mark>& marks) {
  const double cell = std::max(min_spacing(s), 0.1);
  const MarkIndex index(marks, cell);
  const double h = min_spacing(s) / 4;
  std::size_t interior = 0, empty = 0;
  for (double y = s.bbox.y0 + h / 2; y < s.bbox.y1; y += h)
    for (double x = s.bbox.x0 + h / 2; x < s.bbox.x1; x += h) {
      const Vec2 p{x, y};
      if (!inside_mask(s, p)) continue;
      ++interior;
      const double limit = 0.75 * field_spacing(s, p);
      if (index.nearest(p, limit * 1.01, SIZE_MAX) > limit) ++empty;
    }
  return interior == 0 ? 0.0 : double(empty) / double(interior);
}

double largest_empty_disc(const HatchingShape& s, const std::vector<Mark>& marks, Vec2 centre,
                          double radius) {
  const double cell = std::max(min_spacing(s), 0.1);
  const MarkIndex index(marks, cell);
  const double h = min_spacing(s) / 8, cap = 4 * radius + 4 * cell;
  double worst = 0;
  const int n = int(std::ceil(radius / h));
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      const Vec2 p{centre.x + i * h, centre.y + j * h};
      if (distance(p, centre) > radius || !inside_mask(s, p)) continue;
      worst = std::max(worst, index.nearest(p, cap, SIZE_MAX));
    }
  return worst;
}

std::size_t self_overlapping_marks(const HatchingShape& s, const std::vector<Mark>& marks,
                                   bool within_test) {
  std::size_t n = 0;
  for (const Mark& m : marks) {
    const auto& pts = m.points;
    if (pts.size() < 4) continue;
    std::vector<double> along(pts.size(), 0.0);
    for (std::size_t i = 1; i < pts.size(); ++i)
      along[i] =
          along[i - 1] + distance(Vec2{pts[i - 1].x, pts[i - 1].y}, Vec2{pts[i].x, pts[i].y});
    const double total = along.back();
    const bool closed =
        distance(Vec2{pts.front().x, pts.front().y}, Vec2{pts.back().x, pts.back().y}) < 1e-6;
    const double dsep = field_spacing(s, Vec2{pts[0].x, pts[0].y});
    bool overlaps = false;
    for (std::size_t i = 0; i + 1 < pts.size() && !overlaps; ++i)
      for (std::size_t j = i + 2; j + 1 < pts.size() && !overlaps; ++j) {
        const Vec2 a{pts[i].x, pts[i].y}, b{pts[i + 1].x, pts[i + 1].y};
        const Vec2 c{pts[j].x, pts[j].y}, d{pts[j + 1].x, pts[j + 1].y};
        // Apart along the mark: the nearest ends of the two segments, the shorter way round.
        double apart = along[j] - along[i + 1];
        if (closed) apart = std::min(apart, total - along[j + 1] + along[i]);
        if (apart <= 2 * dsep) continue;
        if (segments_cross(a, b, c, d)) {
          overlaps = true;
          break;
        }
        // Segments that do not cross are nearest at an end of one of them.
        const double gap = std::min({point_segment(a, c, d), point_segment(b, c, d),
                                     point_segment(c, a, b), point_segment(d, a, b)});
        if (within_test) {
          overlaps = gap < 0.5 * dsep;
          continue;
        }
        const double widest =
            std::max(pts[i].width, pts[i + 1].width) + std::max(pts[j].width, pts[j + 1].width);
        if (gap >= 0.5 * widest) continue;
        // Ink on ink: at 8 places along each segment, the strokes' half widths there reach
        // across (tapered tips carry their own, thinner, widths).
        constexpr int kPlaces = 8;
        for (int u = 0; u <= kPlaces && !overlaps; ++u)
          for (int v = 0; v <= kPlaces && !overlaps; ++v) {
            const double tu = double(u) / kPlaces, tv = double(v) / kPlaces;
            const Vec2 x = a + (b - a) * tu, y = c + (d - c) * tv;
            const double wx = pts[i].width + (pts[i + 1].width - pts[i].width) * tu;
            const double wy = pts[j].width + (pts[j + 1].width - pts[j].width) * tv;
            overlaps = distance(x, y) < 0.5 * (wx + wy);
          }
      }
    if (overlaps) ++n;
  }
  return n;
}

std::size_t barrier_crossings(const HatchingShape& s, const std::vector<Mark>& marks) {
  std::size_t n = 0;
  for (const Mark& m : marks)
    for (std::size_t i = 1; i < m.points.size(); ++i) {
      const Vec2 p{m.points[i - 1].x, m.points[i - 1].y}, q{m.points[i].x, m.points[i].y};
      for (const Polyline& b : s.barriers)
        for (std::size_t k = 1; k < b.size(); ++k)
          if (segments_cross(p, q, b[k - 1], b[k])) ++n;
    }
  return n;
}

std::size_t points_outside_mask(const HatchingShape& s, const std::vector<Mark>& marks,
                                double tolerance) {
  std::size_t n = 0;
  for (const Mark& m : marks)
    for (const MarkPoint& mp : m.points) {
      const Vec2 p{mp.x, mp.y};
      if (!inside_mask(s, p) && distance_to_mask_edges(s, p) > tolerance) ++n;
    }
  return n;
}

double tangent_agreement(const HatchingShape& s, const std::vector<Mark>& marks, double degrees,
                         double margin) {
  return tangent_agreement_with(
      marks, degrees, [&](Vec2 p) { return field_direction(s, p); },
      [&](Vec2 p) {
        return distance_to_barriers(s, p) > margin &&
               distance_to_mask_edges(s, p) > field_spacing(s, p);
      });
}

std::size_t total_points(const std::vector<Mark>& marks) {
  std::size_t n = 0;
  for (const Mark& m : marks) n += m.points.size();
  return n;
}

}  // namespace burin::test
