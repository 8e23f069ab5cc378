// The pass maths of docs/planning.md ("Width with a real pen") over caller buffers: no heap, no
// exceptions, no std containers, so the host's planner (gcode/src/passes.cpp) and the firmware's
// G-code co-processor (firmware/src/gcode_out.cpp) compile the very same code and cannot drift.
// A mark of width w(s) is drawn by n passes of a nib of width p; pass k sits at offset
//   o_k = (k - (n-1)/2) * (w_max - p) / (n-1)       (o_0 = 0 when n = 1)
// along the spine's normals and is drawn only where |o_k| + p/2 <= w(s)/2. The centre pass
// (k = floor((n-1)/2)) is drawn wherever w > 0, its offset shrinking to fit.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "burin/base/pass_width.hpp"
#include "burin/base/vec2.hpp"

namespace burin::pass_core {

inline Vec2 normalized(Vec2 v) {
  const double l = length(v);
  return l > 0 ? v * (1 / l) : Vec2{0, 0};
}
inline Vec2 left_normal(Vec2 d) {
  return {-d.y, d.x};
}
inline Vec2 lerp(Vec2 a, Vec2 b, double t) {
  return a + (b - a) * t;
}

// Where segments ab and cd cross properly (not at shared end points).
inline bool crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Vec2& at) {
  const Vec2 r = b - a, q = d - c;
  const double den = cross(r, q);
  if (std::abs(den) < 1e-15) return false;
  const double t = cross(c - a, q) / den, u = cross(c - a, r) / den;
  if (t <= 1e-12 || t >= 1 - 1e-12 || u <= 1e-12 || u >= 1 - 1e-12) return false;
  at = a + r * t;
  return true;
}

// Replaces each self-intersection loop by its crossing point (one point per vertex is kept,
// the loop's vertices all moved onto the crossing). An offset curve at distance |o| loops only
// where the spine turns tighter than |o|, so a loop spans at most a few |o| of spine: look
// ahead only that far (arc length `reach`, from the spine's cumulative lengths `s`).
inline void cut_loops(Vec2* p, std::size_t n, const double* s, double reach) {
  for (std::size_t i = 0; i + 3 < n; ++i) {  // segment i against segments i+2 .. n-2
    if (p[i] == p[i + 1]) continue;
    std::size_t last = i + 2;
    while (last + 2 < n && s[last + 1] - s[i + 1] <= reach) ++last;
    for (std::size_t j = last; j >= i + 2; --j) {  // outermost loop first
      Vec2 at;
      if (p[j] == p[j + 1] || !crossing(p[i], p[i + 1], p[j], p[j + 1], at)) continue;
      for (std::size_t k = i + 1; k <= j; ++k) p[k] = at;
      break;
    }
  }
}

// Scratch for offset_polyline over n spine points: dir and seg hold n - 1, arc n.
struct OffsetScratch {
  Vec2* dir;
  double* seg;
  double* arc;
};

// Spine offset by offsets[i] mm along the left normals into out[0, n), the offset clamped to
// the local radius of curvature on the inner side and loops cut out.
inline void offset_polyline(const Vec2* spine, const double* offsets, std::size_t n, Vec2* out,
                            OffsetScratch scratch) {
  if (n < 2) {
    if (n == 1) out[0] = spine[0];
    return;
  }
  Vec2* dir = scratch.dir;
  double* seg = scratch.seg;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    seg[i] = distance(spine[i], spine[i + 1]);
    dir[i] = normalized(spine[i + 1] - spine[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 din = dir[i == 0 ? 0 : i - 1], dout = dir[i + 1 == n ? n - 2 : i];
    Vec2 normal = normalized(left_normal(din) + left_normal(dout));
    if (length(normal) == 0) normal = left_normal(dout);  // a full U-turn
    double o = offsets[i];
    // Miter: keep the offset distance from both adjacent segments (capped at 2x).
    const double c = std::max(0.5, dot(normal, left_normal(dout)));
    if (i > 0 && i + 1 < n) {
      const double turn = std::acos(std::clamp(dot(din, dout), -1.0, 1.0));
      // Radius of curvature from the turning angle and the neighbouring segments.
      const double radius = turn > 1e-9 ? 0.5 * (seg[i - 1] + seg[i]) / turn : 1e300;
      const bool inner = o * dot(normal, dout - din) > 0;
      if (inner && std::abs(o) > 0.9 * radius) o = std::copysign(0.9 * radius, o);
    }
    out[i] = spine[i] + normal * (o / c);
  }
  // Collapse backward steps (the offset running against the spine, the start of a loop) onto
  // the previous point, then cut out any loop that remains.
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 step = out[i] - out[i - 1];
    if (dot(step, dir[i - 1]) < 0 && dot(step, dir[i]) < 0) out[i] = out[i - 1];
  }
  double* arc = scratch.arc;
  double widest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    arc[i] = i > 0 ? arc[i - 1] + seg[i - 1] : 0.0;
    widest = std::max(widest, std::abs(offsets[i]));
  }
  cut_loops(out, n, arc, 8 * widest + 1e-9);
}

// A mark's spine without repeated points (their widths merged by max, negative widths as 0),
// with arc length per point, into p, w, s (capacity n each); returns the point count.
template <class Point>
std::size_t clean_spine(const Point* points, std::size_t n, Vec2* p, double* w, double* s) {
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 v{points[i].x, points[i].y};
    if (m > 0 && distance(p[m - 1], v) < 1e-9) {
      w[m - 1] = std::max(w[m - 1], points[i].width);
      continue;
    }
    s[m] = m == 0 ? 0 : s[m - 1] + distance(p[m - 1], v);
    p[m] = v;
    w[m] = std::max(0.0, points[i].width);
    ++m;
  }
  return m;
}

// Buffers of one pass over n spine points: offsets, margins and the offset curve, n each.
struct PassScratch {
  double* offsets;
  double* f;
  Vec2* q;
  OffsetScratch offset;
};

// Where one pass runs: at nominal offset o from the mark's widest point (docs/planning.md,
// "Width by passes"), or, with `follow`, as pass k of n following the local width
// (follow_point(), "Passes that follow the width").
struct PassPlace {
  double o = 0;
  bool centre = false;
  bool follow = false;
  int k = 0, n = 1;
};

// The pass clipped to where the width covers it, as drawn stretches: add(point, arc length,
// offset) appends to the current stretch, close() ends it (it may be called with an empty
// stretch).
template <class Add, class Close>
void clip_pass(const Vec2* p, const double* w, const double* s, std::size_t n,
               const PassPlace& place, double nib, PassScratch scratch, Add&& add, Close&& close) {
  double* offsets = scratch.offsets;
  double* f = scratch.f;
  const bool centre = place.centre;
  for (std::size_t i = 0; i < n; ++i) {
    if (place.follow)
      follow_point(place.k, place.n, w[i], nib, offsets[i], f[i]);
    else
      pass_point(place.o, w[i], centre, nib, offsets[i], f[i]);
  }
  Vec2* q = scratch.q;
  offset_polyline(p, offsets, n, q, scratch.offset);
  const double eps = 1e-12;
  // The centre pass draws a segment if either end has width; a follow-width pass only where the
  // width exceeds its threshold (where it only just reaches it, the pass would lie under its
  // neighbours); others where f >= 0 (touching the outline counts).
  auto inside = [&](double fa, double fb, double fv) {
    return centre ? (fa > eps || fb > eps) : place.follow ? fv > eps : fv >= -eps;
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double fa = f[i], fb = f[i + 1];
    const bool in_a = inside(fa, fb, fa), in_b = inside(fa, fb, fb);
    const double oa = offsets[i], ob = offsets[i + 1];
    if (in_a && in_b) {
      add(q[i], s[i], oa);
      add(q[i + 1], s[i + 1], ob);
    } else if (in_a) {
      const double t = fa / (fa - fb);
      add(q[i], s[i], oa);
      add(lerp(q[i], q[i + 1], t), s[i] + (s[i + 1] - s[i]) * t, oa + (ob - oa) * t);
      close();
    } else if (in_b) {
      const double t = fa / (fa - fb);
      close();
      add(lerp(q[i], q[i + 1], t), s[i] + (s[i + 1] - s[i]) * t, oa + (ob - oa) * t);
      add(q[i + 1], s[i + 1], ob);
    } else {
      close();
    }
  }
  close();
}

// Pass k of n of a mark w_max wide at its widest, placed the default way or following the
// local width.
inline PassPlace pass_place(int k, int n, double w_max, double nib, bool follow_width) {
  PassPlace place;
  place.o = follow_width ? 0.0 : pass_offset(k, n, w_max, nib);
  // Following the width, pass 0 is the one drawn wherever the mark has width.
  place.centre = follow_width ? k == 0 : k == (n - 1) / 2;
  place.follow = follow_width, place.k = k, place.n = n;
  return place;
}

// A cleaned spine (clean_spine()): n points, widths (mm) and arc lengths (mm).
struct SpineView {
  const Vec2* p;
  const double* w;
  const double* s;
  std::size_t n;
};

// How far point v lies outside the mark's outline (negative inside): distance to the spine
// minus half the local width, over spine segments with arc length in [s_lo, s_hi]. A segment
// without width at either end has no outline: a move along a stretch where the mark's width is
// 0 is outside it (else the chain kept the pen down along it and drew a nib where the mark
// asks for no ink: a tone layer where it ends, docs/tone.md).
inline double outside_outline(const SpineView& sp, Vec2 v, double s_lo, double s_hi) {
  double best = 1e300;
  // Only the segments in the arc-length window (binary search to its start).
  const double* first = std::upper_bound(sp.s, sp.s + sp.n, s_lo);
  const std::size_t from = first == sp.s ? 0 : std::size_t(first - sp.s) - 1;
  for (std::size_t i = from; i + 1 < sp.n && sp.s[i] <= s_hi; ++i) {
    if (!(sp.w[i] > 0) && !(sp.w[i + 1] > 0)) continue;
    const Vec2 d = sp.p[i + 1] - sp.p[i];
    const double len2 = dot(d, d);
    const double t = len2 > 0 ? std::clamp(dot(v - sp.p[i], d) / len2, 0.0, 1.0) : 0;
    const double w = sp.w[i] + (sp.w[i + 1] - sp.w[i]) * t;
    best = std::min(best, distance(v, sp.p[i] + d * t) - w / 2);
  }
  return best;
}

// The straight pen-down move a -> b keeps its centre line inside the outline (sampled every
// quarter nib width; at most 256 samples).
inline bool join_inside(const SpineView& sp, Vec2 a, double sa, Vec2 b, double sb, double w_max,
                        double nib) {
  const double lo = std::min(sa, sb) - w_max, hi = std::max(sa, sb) + w_max;
  const double len = distance(a, b);
  if (len > std::abs(sb - sa) + 2 * w_max) return false;  // not a local move
  const int samples = std::clamp(int(len / (nib / 4)) + 2, 3, 256);
  for (int k = 0; k < samples; ++k)
    if (outside_outline(sp, lerp(a, b, double(k) / (samples - 1)), lo, hi) > 1e-6) return false;
  return true;
}

// One drawn stretch of a pass inside a flat point buffer, with the spine arc length at its
// first and last point.
struct Piece {
  std::size_t begin = 0, count = 0;
  double s0 = 0, s1 = 0;
};

// Collects one pass's stretches from clip_pass() (add / close) into caller buffers: a stretch
// keeps points more than 1e-9 mm apart and is kept when it has two or more. A pass over n
// spine points gives at most 2 (n - 1) points and n - 1 stretches.
struct PassPieces {
  Vec2* points;
  std::size_t point_capacity;
  Piece* pieces;
  std::size_t piece_capacity;
  std::size_t point_count = 0, piece_count = 0;
  bool overflow = false;  // a buffer was full: the pass is incomplete
  Piece cur{};

  void clear() { point_count = piece_count = 0, cur = Piece{}; }
  void add(Vec2 v, double s, double) {
    if (cur.count == 0) cur.begin = point_count, cur.s0 = s;
    if (cur.count == 0 || distance(points[point_count - 1], v) > 1e-9) {
      if (point_count == point_capacity) {
        overflow = true;
        return;
      }
      points[point_count++] = v;
      ++cur.count;
    }
    cur.s1 = s;
  }
  void close() {
    if (cur.count >= 2) {
      if (piece_count < piece_capacity)
        pieces[piece_count++] = cur;
      else
        overflow = true;
    } else if (cur.count == 1) {
      point_count = cur.begin;  // a lone point is no stretch
    }
    cur = Piece{};
  }
};

// Serpentine chaining (docs/planning.md): whole passes alternate direction — a pass whose end
// is nearer where the chain stopped is walked from its last piece back to its first — and each
// piece is appended while the joining move stays inside the mark; otherwise the pen lifts for
// that short hop only. The sink gets begin(), point(v) per point, end() per pen-down path.
struct Chain {
  bool open = false;
  Vec2 back{};
  double s = 0;

  template <class Sink>
  void pass(const SpineView& sp, const PassPieces& pp, double w_max, double nib, Sink& sink) {
    if (pp.piece_count == 0) return;
    const std::size_t last = pp.piece_count - 1;
    const bool backward = open && std::abs(pp.pieces[last].s1 - s) < std::abs(pp.pieces[0].s0 - s);
    for (std::size_t j = 0; j <= last; ++j) {
      const Piece& pc = pp.pieces[backward ? last - j : j];
      const Vec2* pts = pp.points + pc.begin;
      const Vec2 front = backward ? pts[pc.count - 1] : pts[0];
      const double s0 = backward ? pc.s1 : pc.s0, s1 = backward ? pc.s0 : pc.s1;
      if (open && !join_inside(sp, back, s, front, s0, w_max, nib)) {
        sink.end();
        open = false;
      }
      if (!open) sink.begin();
      open = true;
      for (std::size_t i = 0; i < pc.count; ++i) sink.point(pts[backward ? pc.count - 1 - i : i]);
      back = backward ? pts[0] : pts[pc.count - 1];
      s = s1;
    }
  }
  template <class Sink>
  void finish(Sink& sink) {
    if (open) sink.end();
    open = false;
  }
};

// Every pass of a mark, clipped and chained into the sink: the one loop the host planner and
// the firmware share. False when a pass overflowed `pp` (that pass and the rest are not drawn);
// buffers of pass_core's bounds (2 (n - 1) points, n - 1 stretches) never overflow.
// `follow_width`: the passes follow the local width (follow_point()), as tone shapes ask.
template <class Sink>
bool chain_passes(const SpineView& sp, double w_max, double nib, int passes_option,
                  PassScratch scratch, PassPieces& pp, Sink& sink, bool follow_width = false) {
  Chain chain;
  const int passes = pass_count(w_max, nib, passes_option);
  for (int k = 0; k < passes; ++k) {
    pp.clear();
    clip_pass(
        sp.p, sp.w, sp.s, sp.n, pass_place(k, passes, w_max, nib, follow_width), nib, scratch,
        [&](Vec2 v, double s, double o) { pp.add(v, s, o); }, [&] { pp.close(); });
    if (pp.overflow) return false;
    chain.pass(sp, pp, w_max, nib, sink);
  }
  chain.finish(sink);
  return true;
}

}  // namespace burin::pass_core
