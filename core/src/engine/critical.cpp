// Critical points of the direction field (docs/engine.md, "Critical points and loops"; the
// critical-point handling the paper's Section 6 lists as missing): found once from the field
// grid by the Poincare index of each quad of cell centres, classified by how the field meets
// the rays from the point, and seeded before anything else so the marks around them start
// there: a ring 3/4 d_sep out around a centre, seeds d_sep apart on the circle 2 d_sep out
// around a source. No memory beyond the engine's own fixed table.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine_internal.hpp"

namespace burin::core::engine {

namespace {

// The tensor's deviator (xx - yy, 2 xy): the doubled angle of its direction as a vector, so a
// loop around a critical point of index i winds 2 i times around the origin (orientation
// fields have half-integer indices: 1/2 for a wedge, 1 for a centre or a source, -1 a saddle).
Vec2 deviator(const Tensor& t) {
  return {t.xx - t.yy, 2 * t.xy};
}

// The deviator at cell centre (c, r) of the shape's direction grid.
Vec2 deviator_at(const ShapeView& shape, int c, int r) {
  return deviator(shape.direction[std::size_t(r) * std::size_t(shape.cols) + std::size_t(c)]);
}

// The signed crossing of the positive x half-axis by the segment a -> b: the winding number's
// share of one edge of the bilinear field along a quad side (linear in the deviator there). The
// half-open rule and a crossing point computed from the lower end make it exactly antisymmetric,
// so the windings of neighbouring quads add up to their union's.
int crossing(Vec2 a, Vec2 b) {
  const bool a_below = a.y < 0, b_below = b.y < 0;
  if (a_below == b_below) return 0;
  const Vec2 lo = a_below ? a : b, hi = a_below ? b : a;
  const double x = lo.x + (hi.x - lo.x) * (-lo.y / (hi.y - lo.y));
  if (!(x > 0)) return 0;
  return a_below ? 1 : -1;
}

constexpr int kRays = 32;  // directions sampled around a point to classify it

// The unit direction of ray k of kRays.
Vec2 ray_direction(int k) {
  const double a = 2 * std::numbers::pi * k / kRays;
  return {std::cos(a), std::sin(a)};
}
// Steps a turn of a centre's innermost ring (16 raised the vortex disc's CV to 0.010, 8 gives
// 0.005; docs/engine.md).
constexpr double kRingSteps = 8;
constexpr double kTangential = 0.35;  // |cos| between field and ray: below, the field goes round
constexpr double kRadial = 0.7;       // above, the field runs along the ray
}  // namespace

// Where the bilinear deviator of quad (c, r) comes closest to zero (Newton from its middle,
// kept inside the quad), and |deviator| there over the largest corner's (plus a hair for
// being off the middle).
double Engine::vanishing_point(int c, int r, Vec2& p) const {
  auto at = [&](int i, int j) { return deviator_at(shape_, i, j); };
  const Vec2 u[4] = {at(c, r), at(c + 1, r), at(c + 1, r + 1), at(c, r + 1)};
  auto value = [&](double fx, double fy) {
    return u[0] * ((1 - fx) * (1 - fy)) + u[1] * (fx * (1 - fy)) + u[2] * (fx * fy) +
           u[3] * ((1 - fx) * fy);
  };
  double fx = 0.5, fy = 0.5;
  for (int it = 0; it < 12; ++it) {
    const Vec2 f = value(fx, fy);
    const Vec2 dx = (u[1] - u[0]) * (1 - fy) + (u[2] - u[3]) * fy;
    const Vec2 dy = (u[3] - u[0]) * (1 - fx) + (u[2] - u[1]) * fx;
    const double det = dx.x * dy.y - dy.x * dx.y;
    if (!(std::fabs(det) > 1e-300)) break;
    fx = std::clamp(fx - (f.x * dy.y - dy.x * f.y) / det, 0.0, 1.0);
    fy = std::clamp(fy - (dx.x * f.y - f.x * dx.y) / det, 0.0, 1.0);
  }
  double scale = 0;
  for (const Vec2& v : u) scale = std::max(scale, length(v));
  const BBox& b = shape_.bbox;
  p = {b.x0 + (c + 0.5 + fx) * shape_.cell_w(), b.y0 + (r + 0.5 + fy) * shape_.cell_h()};
  // Ties (antipodal neighbours interpolate to zero all along their side) go to the root nearest
  // a quad's middle.
  const double off_middle = 1e-3 * (std::fabs(fx - 0.5) + std::fabs(fy - 0.5));
  return scale > 0 ? length(value(fx, fy)) / scale + off_middle : 1e300;
}

void Engine::find_critical_points() {
  critical_count_ = 0;
  const int cols = shape_.cols, rows = shape_.rows;
  if (cols < 2 || rows < 2) return;
  const double cw = shape_.cell_w(), ch = shape_.cell_h();
  auto at = [&](int c, int r) { return deviator_at(shape_, c, r); };
  auto dead = [&](int c, int r) {
    return dead_ != nullptr && dead_[std::size_t(r) * std::size_t(cols) + std::size_t(c)] != 0;
  };
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c) {
      const Vec2 u[4] = {at(c, r), at(c + 1, r), at(c + 1, r + 1), at(c, r + 1)};
      int winding = 0;
      for (int k = 0; k < 4; ++k) winding += crossing(u[k], u[(k + 1) % 4]);
      if (winding == 0) continue;
      if (dead(c, r) || dead(c + 1, r) || dead(c + 1, r + 1) || dead(c, r + 1)) continue;
      // Next to a critical point neighbouring centres differ by up to 180 degrees of doubled
      // angle, so its winding can land in a quad beside the one holding it: the point is
      // where the bilinear deviator vanishes in this quad or one of its eight neighbours.
      Vec2 p;
      double best = 1e300;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int qc = c + dc, qr = r + dr;
          if (qc < 0 || qr < 0 || qc + 1 >= cols || qr + 1 >= rows) continue;
          Vec2 q;
          const double residual = vanishing_point(qc, qr, q);
          if (residual < best) {
            best = residual;
            p = q;
          }
        }
      // A point split between quads (it sits on their common side or corner) is one point.
      bool merged = false;
      for (std::size_t i = 0; i < critical_count_ && !merged; ++i)
        if (std::fabs(critical_[i].p.x - p.x) <= 1.01 * cw &&
            std::fabs(critical_[i].p.y - p.y) <= 1.01 * ch) {
          critical_[i].winding += winding;
          merged = true;
        }
      if (merged) continue;
      if (critical_count_ == kMaxCritical) continue;  // beyond the table: seeded as before
      critical_[critical_count_++] = {p, winding, CriticalKind::other};
    }
  // Cancelling pairs (noise in the grid) are no point at all; the rest are classified.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < critical_count_; ++i) {
    CriticalPoint cp = critical_[i];
    if (cp.winding == 0) continue;
    cp.kind = classify(cp);
    critical_[kept++] = cp;
  }
  critical_count_ = kept;
  stats_.critical_points = kept;
}

// How the field meets the rays from p: mostly across them (a centre), along them (a source or
// a sink: one kind for an orientation field), or an index of -1 (a saddle).
CriticalKind Engine::classify(const CriticalPoint& cp) const {
  if (cp.winding == -2) return CriticalKind::saddle;
  if (cp.winding != 2) return CriticalKind::other;
  // Outside the quads around the point: inside them bilinear blending of the corners' tensors
  // leaves little of the pattern (a vortex's quad is isotropic at the middle of each side).
  const double radius = 1.5 * std::max(shape_.cell_w(), shape_.cell_h());
  double sum = 0;
  int n = 0;
  for (int k = 0; k < kRays; ++k) {
    const Vec2 ray = ray_direction(k);
    const FieldSample f = sampler_.sample_direction(cp.p + ray * radius);
    if (!f.valid || !f.dir_valid) continue;
    sum += std::fabs(dot(f.dir, ray));
    ++n;
  }
  if (n == 0) return CriticalKind::other;
  const double mean = sum / n;
  return mean <= kTangential ? CriticalKind::centre
         : mean >= kRadial   ? CriticalKind::source
                             : CriticalKind::other;
}

// The next seed around a critical point, for each point in turn: around a centre, the first
// direction in which the field is tangential to the circle 3/4 d_sep out (its streamline is
// the innermost ring; the other directions' seeds fall on it and are refused); around a source
// or sink, every d_sep along the circle 2 d_sep out (radial marks converging from all sides,
// stopped by d_test as anywhere). A saddle gets none: seeds at its hyperbolas' vertices were
// tried (d_sep/2 out) and left more ink gaps in small masks than the placement without them
// (docs/engine.md).
bool Engine::next_critical_seed(Vec2& p) {
  while (critical_next_ < critical_count_) {
    const CriticalPoint& cp = critical_[critical_next_];
    const FieldSample s = sampler_.sample_scalars(cp.p);
    const double dsep = s.valid ? s.spacing : plan_.min_spacing;
    const bool source = cp.kind == CriticalKind::source;
    const double radius = (source ? 2 : 0.75) * dsep;
    // Rays about d_sep apart along the source's circle.
    const int every = std::max(1, int(std::floor(kRays * dsep / (2 * std::numbers::pi * radius))));
    while (critical_ray_ < kRays &&
           (cp.kind == CriticalKind::centre || cp.kind == CriticalKind::source)) {
      const int k = critical_ray_++;
      const Vec2 ray = ray_direction(k);
      const Vec2 q = cp.p + ray * radius;
      if (source) {
        if (k % every != 0) continue;
        p = q;
        return true;
      }
      const FieldSample f = sampler_.sample_direction(q);
      if (!f.valid || !f.dir_valid || std::fabs(dot(f.dir, ray)) > kTangential) continue;
      // At least kRingSteps steps a turn: at the engine's step (d_sep) the ring, 4.7 steps
      // round, was a pentagon, in a coarse grid's field a self-crossing one.
      ring_step_ = std::min(plan_.step, 2 * std::numbers::pi * radius / kRingSteps);
      p = q;
      return true;
    }
    ++critical_next_;
    critical_ray_ = 0;
  }
  return false;
}

// Seeds closer than d_sep/2 to a centre or a source start where the field has no direction:
// inside a centre's innermost ring such a seed traced a loop too small to close, both ends
// tapered into a blot.
bool Engine::near_critical_point(Vec2 p, double spacing) const {
  for (std::size_t i = 0; i < critical_count_; ++i) {
    if (critical_[i].kind != CriticalKind::centre && critical_[i].kind != CriticalKind::source)
      continue;
    const double r = 0.5 * spacing;
    const Vec2 d = p - critical_[i].p;
    if (dot(d, d) < r * r) return true;
  }
  return false;
}

}  // namespace burin::core::engine
