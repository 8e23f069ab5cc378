#include "burin/gcode/passes.hpp"

#include "burin/gcode/pass_core.hpp"

#include <algorithm>
#include <cmath>

namespace burin {
namespace {

using pass_core::lerp;

// The mark's spine without repeated points, with arc length per point.
struct Spine {
  Polyline p;
  std::vector<double> w, s;
};
Spine clean_spine(const Mark& mark) {
  const std::size_t n = mark.points.size();
  Spine sp{Polyline(n), std::vector<double>(n), std::vector<double>(n)};
  const std::size_t m =
      pass_core::clean_spine(mark.points.data(), n, sp.p.data(), sp.w.data(), sp.s.data());
  sp.p.resize(m), sp.w.resize(m), sp.s.resize(m);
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
  std::vector<double> offsets(n), f(n), seg(n), arc(n);
  Polyline q(n), dir(n);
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
  pass_core::clip_pass(sp.p.data(), sp.w.data(), sp.s.data(), n, o, centre, nib,
                       {offsets.data(), f.data(), q.data(), {dir.data(), seg.data(), arc.data()}},
                       add, close);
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

}  // namespace

int pass_count(double max_width, double nib_width, int passes_option) {
  return pass_core::pass_count(max_width, nib_width, passes_option);
}

double pass_offset(int k, int n, double max_width, double nib_width) {
  return pass_core::pass_offset(k, n, max_width, nib_width);
}

Polyline offset_polyline(const Polyline& spine, const std::vector<double>& offsets) {
  const std::size_t n = spine.size();
  Polyline out(n), dir(n);
  std::vector<double> seg(n), arc(n);
  pass_core::offset_polyline(spine.data(), offsets.data(), n, out.data(),
                             {dir.data(), seg.data(), arc.data()});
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
