#include "burin/gcode/passes.hpp"

#include <algorithm>
#include <cmath>

namespace burin {
namespace {

Vec2 normalized(Vec2 v) {
  const double l = length(v);
  return l > 0 ? v * (1 / l) : Vec2{0, 0};
}
Vec2 left_normal(Vec2 d) {
  return {-d.y, d.x};
}
Vec2 lerp(Vec2 a, Vec2 b, double t) {
  return a + (b - a) * t;
}

// The mark's spine without repeated points, with arc length per point.
struct Spine {
  Polyline p;
  std::vector<double> w, s;
};
Spine clean_spine(const Mark& mark) {
  Spine sp;
  for (const MarkPoint& q : mark.points) {
    const Vec2 v{q.x, q.y};
    if (!sp.p.empty() && distance(sp.p.back(), v) < 1e-9) {
      sp.w.back() = std::max(sp.w.back(), q.width);
      continue;
    }
    sp.s.push_back(sp.p.empty() ? 0 : sp.s.back() + distance(sp.p.back(), v));
    sp.p.push_back(v);
    sp.w.push_back(std::max(0.0, q.width));
  }
  return sp;
}

// A drawn stretch of one pass: points plus the spine arc length and offset at its two ends.
struct Piece {
  Polyline points;
  double s0 = 0, s1 = 0;
  double o0 = 0, o1 = 0;
};

// Pass at nominal offset `o` clipped to where the width covers it.
std::vector<Piece> clip_pass(const Spine& sp, double o, bool centre, double nib) {
  const std::size_t n = sp.p.size();
  std::vector<double> offsets(n), f(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (centre) {
      // Wherever w > 0; shrink toward the spine so the nib stays inside while it can.
      const double room = std::max(0.0, (sp.w[i] - nib) / 2);
      offsets[i] = std::copysign(std::min(std::abs(o), room), o);
      f[i] = sp.w[i];
    } else {
      offsets[i] = o;
      f[i] = sp.w[i] / 2 - std::abs(o) - nib / 2;
    }
  }
  const Polyline q = offset_polyline(sp.p, offsets);
  std::vector<Piece> pieces;
  Piece cur;
  auto close = [&] {
    if (cur.points.size() >= 2) pieces.push_back(cur);
    cur = Piece{};
  };
  auto add = [&](Vec2 v, double s, double off) {
    if (cur.points.empty()) cur.s0 = s, cur.o0 = off;
    if (cur.points.empty() || distance(cur.points.back(), v) > 1e-9) cur.points.push_back(v);
    cur.s1 = s, cur.o1 = off;
  };
  const double eps = 1e-12;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double fa = f[i], fb = f[i + 1];
    // The centre pass draws a segment if either end has width; others need f >= 0.
    const bool in_a = centre ? (fa > eps || fb > eps) : fa >= -eps;
    const bool in_b = centre ? (fa > eps || fb > eps) : fb >= -eps;
    const auto at = [&](double t) {
      return std::pair{lerp(q[i], q[i + 1], t), sp.s[i] + (sp.s[i + 1] - sp.s[i]) * t};
    };
    const double oa = offsets[i], ob = offsets[i + 1];
    if (in_a && in_b) {
      add(q[i], sp.s[i], oa);
      add(q[i + 1], sp.s[i + 1], ob);
    } else if (in_a) {
      const double t = fa / (fa - fb);
      add(q[i], sp.s[i], oa);
      const auto [v, s] = at(t);
      add(v, s, oa + (ob - oa) * t);
      close();
    } else if (in_b) {
      const double t = fa / (fa - fb);
      const auto [v, s] = at(t);
      close();
      add(v, s, oa + (ob - oa) * t);
      add(q[i + 1], sp.s[i + 1], ob);
    } else {
      close();
    }
  }
  close();
  return pieces;
}

// How far point v lies outside the mark's outline (negative inside): distance to the spine
// minus half the local width, over spine segments with arc length in [s_lo, s_hi].
double outside_outline(const Spine& sp, Vec2 v, double s_lo, double s_hi) {
  double best = 1e300;
  // Only the segments in the arc-length window (binary search to its start).
  const auto first = std::upper_bound(sp.s.begin(), sp.s.end(), s_lo);
  const std::size_t from = first == sp.s.begin() ? 0 : std::size_t(first - sp.s.begin()) - 1;
  for (std::size_t i = from; i + 1 < sp.p.size() && sp.s[i] <= s_hi; ++i) {
    const Vec2 d = sp.p[i + 1] - sp.p[i];
    const double len2 = dot(d, d);
    const double t = len2 > 0 ? std::clamp(dot(v - sp.p[i], d) / len2, 0.0, 1.0) : 0;
    const double w = sp.w[i] + (sp.w[i + 1] - sp.w[i]) * t;
    best = std::min(best, distance(v, sp.p[i] + d * t) - w / 2);
  }
  return best;
}

// The straight pen-down move a -> b stays inside the mark (checked at 9 points).
// The straight pen-down move a -> b keeps its centre line inside the outline (sampled every
// quarter nib width; at most 256 samples).
bool join_inside(const Spine& sp, Vec2 a, double sa, Vec2 b, double sb, double w_max, double nib) {
  const double lo = std::min(sa, sb) - w_max, hi = std::max(sa, sb) + w_max;
  const double len = distance(a, b);
  if (len > std::abs(sb - sa) + 2 * w_max) return false;  // not a local move
  const int samples = std::clamp(int(len / (nib / 4)) + 2, 3, 256);
  for (int k = 0; k < samples; ++k)
    if (outside_outline(sp, lerp(a, b, double(k) / (samples - 1)), lo, hi) > 1e-6) return false;
  return true;
}

// Where segments ab and cd cross properly (not at shared end points).
bool crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Vec2& at) {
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
void cut_loops(Polyline& p, const std::vector<double>& s, double reach) {
  const std::size_t n = p.size();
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

}  // namespace

int pass_count(double max_width, double nib_width, int passes_option) {
  if (passes_option > 0) return passes_option;
  if (!(nib_width > 0) || !(max_width > nib_width)) return 1;
  return std::max(1, int(std::ceil(max_width / nib_width - 1e-9)));
}

double pass_offset(int k, int n, double max_width, double nib_width) {
  if (n <= 1) return 0;
  const double spread = std::max(0.0, max_width - nib_width);
  return (k - (n - 1) / 2.0) * spread / (n - 1);
}

Polyline offset_polyline(const Polyline& spine, const std::vector<double>& offsets) {
  const std::size_t n = spine.size();
  Polyline out(n);
  if (n < 2) {
    if (n == 1) out[0] = spine[0];
    return out;
  }
  std::vector<Vec2> dir(n - 1);
  std::vector<double> seg(n - 1);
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
  std::vector<double> arc(n, 0.0);
  double widest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) arc[i] = arc[i - 1] + seg[i - 1];
    widest = std::max(widest, std::abs(offsets[i]));
  }
  cut_loops(out, arc, 8 * widest + 1e-9);
  return out;
}

namespace {
// Pieces in pass order (one side of the mark to the other).
std::vector<Piece> all_pieces(const Spine& sp, double w_max, double nib, int passes_option,
                              std::vector<int>* pass_of_piece) {
  const int n = pass_count(w_max, nib, passes_option);
  const int centre = (n - 1) / 2;
  std::vector<Piece> pieces;
  for (int k = 0; k < n; ++k)
    for (Piece& p : clip_pass(sp, pass_offset(k, n, w_max, nib), k == centre, nib)) {
      pieces.push_back(std::move(p));
      if (pass_of_piece) pass_of_piece->push_back(k);
    }
  return pieces;
}
}  // namespace

std::vector<std::pair<int, Polyline>> mark_pass_pieces(const Mark& mark, double nib,
                                                       int passes_option) {
  std::vector<std::pair<int, Polyline>> out;
  const Spine sp = clean_spine(mark);
  if (sp.p.size() < 2) return out;
  const double w_max = *std::max_element(sp.w.begin(), sp.w.end());
  if (!(w_max > 0)) return {{0, sp.p}};
  std::vector<int> pass;
  std::vector<Piece> pieces = all_pieces(sp, w_max, nib, passes_option, &pass);
  for (std::size_t i = 0; i < pieces.size(); ++i)
    out.push_back({pass[i], std::move(pieces[i].points)});
  return out;
}

std::vector<Polyline> mark_passes(const Mark& mark, double nib, int passes_option) {
  std::vector<Polyline> out;
  const Spine sp = clean_spine(mark);
  if (sp.p.empty()) return out;
  if (sp.p.size() == 1) return {Polyline{sp.p[0]}};
  const double w_max = *std::max_element(sp.w.begin(), sp.w.end());
  if (!(w_max > 0)) return {sp.p};  // no width data: the spine itself
  std::vector<int> pass;
  std::vector<Piece> pieces = all_pieces(sp, w_max, nib, passes_option, &pass);
  // Serpentine: whole passes alternate direction — a pass whose end is nearer where the chain
  // stopped is walked from its last piece back to its first — and each piece is appended while
  // the joining move stays inside the mark; otherwise the pen lifts for that short hop only.
  // (Orienting each piece on its own would send the next piece of a broken pass back to the
  // mark's first end, the pen crossing the whole mark between two pieces.)
  Polyline chain;
  double chain_s = 0;
  for (std::size_t first = 0; first < pieces.size();) {
    std::size_t last = first;
    while (last + 1 < pieces.size() && pass[last + 1] == pass[first]) ++last;
    const bool backward = !chain.empty() && std::abs(pieces[last].s1 - chain_s) <
                                                std::abs(pieces[first].s0 - chain_s);
    for (std::size_t j = 0; j <= last - first; ++j) {
      Piece& piece = pieces[backward ? last - j : first + j];
      if (backward) {
        std::reverse(piece.points.begin(), piece.points.end());
        std::swap(piece.s0, piece.s1);
      }
      if (!chain.empty()) {
        if (join_inside(sp, chain.back(), chain_s, piece.points.front(), piece.s0, w_max, nib)) {
          chain.insert(chain.end(), piece.points.begin(), piece.points.end());
          chain_s = piece.s1;
          continue;
        }
        out.push_back(std::move(chain));
        chain.clear();
      }
      chain = piece.points;
      chain_s = piece.s1;
    }
    first = last + 1;
  }
  if (!chain.empty()) out.push_back(std::move(chain));
  return out;
}

void simplify_polyline(Polyline& pts, std::vector<double>* z, double tolerance) {
  keep_points(pts, z, simplify_keep(pts, z, tolerance));
}

void keep_points(Polyline& pts, std::vector<double>* z, const std::vector<char>& keep) {
  if (keep.size() != pts.size()) return;
  std::size_t w = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (keep[i]) {
      pts[w] = pts[i];
      if (z && !z->empty()) (*z)[w] = (*z)[i];
      ++w;
    }
  pts.resize(w);
  if (z && !z->empty()) z->resize(w);
}

std::vector<char> simplify_keep(const Polyline& pts, const std::vector<double>* z,
                                double tolerance) {
  const std::size_t n = pts.size();
  std::vector<char> keep(n, 1);
  if (n < 3 || !(tolerance > 0)) return keep;
  std::fill(keep.begin(), keep.end(), 0);
  keep[0] = keep[n - 1] = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
  const double tol2 = tolerance * tolerance;
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const Vec2 d = pts[b] - pts[a];
    const double len2 = dot(d, d);
    double worst = -1;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double t = len2 > 0 ? std::clamp(dot(pts[i] - pts[a], d) / len2, 0.0, 1.0) : 0;
      const Vec2 e = pts[i] - (pts[a] + d * t);
      // In Z-pressure mode a change of depth must survive too.
      double err = dot(e, e);
      if (z && !z->empty()) {
        const double dz = (*z)[i] - ((*z)[a] + ((*z)[b] - (*z)[a]) * t);
        err = std::max(err, dz * dz);
      }
      if (err > worst) worst = err, at = i;
    }
    if (worst > tol2) {
      keep[at] = 1;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  return keep;
}

}  // namespace burin
