#include "burin/gcode/passes.hpp"

#include "burin/gcode/pass_core.hpp"

#include <algorithm>
#include <cmath>

namespace burin::gcode {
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

// One pass (pass_core::pass_place()) clipped to where the width covers it.
std::vector<Piece> clip_pass(const Spine& sp, const pass_core::PassPlace& place, double nib) {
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
  pass_core::clip_pass(sp.p.data(), sp.w.data(), sp.s.data(), n, place, nib,
                       {offsets.data(), f.data(), q.data(), {dir.data(), seg.data(), arc.data()}},
                       add, close);
  return pieces;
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
                              bool follow_width, std::vector<int>* pass_of_piece) {
  const int n = pass_count(w_max, nib, passes_option);
  std::vector<Piece> pieces;
  for (int k = 0; k < n; ++k)
    for (Piece& p : clip_pass(sp, pass_core::pass_place(k, n, w_max, nib, follow_width), nib)) {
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
  std::vector<Piece> pieces =
      all_pieces(sp, w_max, nib, passes_option, mark.passes_follow_width, &pass);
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
  // Pass by pass into flat buffers (pass_core's bounds), chained as the firmware chains them.
  const std::size_t n = sp.p.size();
  std::vector<double> offsets(n), f(n), seg(n), arc(n);
  Polyline q(n), dir(n), points(2 * n);
  std::vector<pass_core::Piece> pieces(n);
  pass_core::PassPieces pp{points.data(), points.size(), pieces.data(), pieces.size()};
  const pass_core::SpineView view{sp.p.data(), sp.w.data(), sp.s.data(), n};
  struct Sink {
    std::vector<Polyline>& out;
    void begin() { out.emplace_back(); }
    void point(Vec2 v) { out.back().push_back(v); }
    void end() {}
  } sink{out};
  // Sized to pass_core's bounds, so no pass can overflow.
  pass_core::chain_passes(
      view, w_max, nib, passes_option,
      {offsets.data(), f.data(), q.data(), {dir.data(), seg.data(), arc.data()}}, pp, sink,
      mark.passes_follow_width);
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

}  // namespace burin::gcode
