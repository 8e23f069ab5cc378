#include "burin/gcode/passes.hpp"

#include "burin/gcode/pass_core.hpp"

#include <algorithm>
#include <cmath>

using namespace burin::core;  // scenes, marks, fields and the engine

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

// A drawn stretch of one pass: points with the spine arc length at each, plus the arc length
// and offset at its two ends.
struct Piece {
  Polyline points;
  std::vector<double> s;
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
    if (cur.points.empty() || distance(cur.points.back(), v) > 1e-9)
      cur.points.push_back(v), cur.s.push_back(s);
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

std::vector<RingPiece> mark_ring_pieces(const Mark& mark, double nib, int passes_option) {
  std::vector<RingPiece> out;
  const Spine sp = clean_spine(mark);
  if (sp.p.size() < 2) return out;
  const double w_max = *std::max_element(sp.w.begin(), sp.w.end());
  if (!(w_max > 0)) return {{0, sp.p, false}};
  std::vector<int> pass;
  std::vector<Piece> pieces =
      all_pieces(sp, w_max, nib, passes_option, mark.passes_follow_width, &pass);
  const pass_core::SpineView view{sp.p.data(), sp.w.data(), sp.s.data(), sp.p.size()};
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    std::size_t next = i + 1;  // the next piece of pass[i], the first after the last
    if (next == pieces.size() || pass[next] != pass[i])
      while (next > 0 && pass[next - 1] == pass[i]) --next;
    const Piece &a = pieces[i], &b = pieces[next];
    out.push_back({pass[i],
                   {},
                   next != i && pass_core::join_inside(view, a.points.back(), a.s1,
                                                       b.points.front(), b.s0, w_max, nib)});
  }
  for (std::size_t i = 0; i < pieces.size(); ++i) out[i].line = std::move(pieces[i].points);
  return out;
}

std::vector<std::pair<int, Polyline>> mark_pass_pieces(const Mark& mark, double nib,
                                                       int passes_option) {
  std::vector<std::pair<int, Polyline>> out;
  for (RingPiece& p : mark_ring_pieces(mark, nib, passes_option))
    out.push_back({p.pass, std::move(p.line)});
  return out;
}

namespace {

// Piece p cut at arc length `at` (strictly inside it): the part before, then the part after.
std::pair<Piece, Piece> cut_piece(const Piece& p, double at) {
  std::size_t i = 0;
  while (i + 2 < p.s.size() && p.s[i + 1] <= at) ++i;
  const double t = (at - p.s[i]) / (p.s[i + 1] - p.s[i]);
  const Vec2 v = lerp(p.points[i], p.points[i + 1], std::clamp(t, 0.0, 1.0));
  Piece a, b;
  a.points.assign(p.points.begin(), p.points.begin() + long(i) + 1);
  a.s.assign(p.s.begin(), p.s.begin() + long(i) + 1);
  a.points.push_back(v), a.s.push_back(at);
  b.points = {v}, b.s = {at};
  b.points.insert(b.points.end(), p.points.begin() + long(i) + 1, p.points.end());
  b.s.insert(b.s.end(), p.s.begin() + long(i) + 1, p.s.end());
  a.s0 = p.s0, a.s1 = at, b.s0 = at, b.s1 = p.s1;
  return {a, b};
}

// Follow-width passes in sweep order: along the mark, each wide stretch (where the last pass,
// the other edge, is drawn) gets all its passes before the pen moves on — pass 0 across it,
// the last pass back, the passes between it to and fro. Pass-by-pass order (pass 0 along the
// whole mark, then each other pass back along it) hops over every narrow stretch instead; the
// cheaper of the two is drawn (mark_passes()).
std::vector<Piece> sweep_pieces(const Spine& sp, double w_max, double nib, int passes_option) {
  const int n = pass_count(w_max, nib, passes_option);
  std::vector<std::vector<Piece>> by_pass(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    by_pass[std::size_t(k)] = clip_pass(sp, pass_core::pass_place(k, n, w_max, nib, true), nib);
  const std::vector<Piece>& wide = by_pass.back();
  std::vector<char> done(wide.size(), 0);
  std::vector<Piece> out;
  auto stretch = [&](std::size_t j) {  // the wide stretch j's passes after pass 0
    done[j] = 1;
    out.push_back(wide[j]);
    for (int k = 1; k + 1 < n; ++k) {
      std::vector<const Piece*> in;
      for (const Piece& p : by_pass[std::size_t(k)])
        if (p.s0 >= wide[j].s0 - 1e-9 && p.s1 <= wide[j].s1 + 1e-9) in.push_back(&p);
      if (k % 2 == 0) std::reverse(in.begin(), in.end());
      for (const Piece* p : in) out.push_back(*p);
    }
  };
  for (const Piece& p0 : by_pass.front()) {
    Piece rest = p0;
    for (std::size_t j = 0; j < wide.size(); ++j)
      for (double at : {wide[j].s0, wide[j].s1})
        if (at > rest.s0 + 1e-9 && at < rest.s1 - 1e-9) {
          auto [head, tail] = cut_piece(rest, at);
          out.push_back(std::move(head));
          if (at == wide[j].s1 && !done[j]) stretch(j);
          rest = std::move(tail);
        }
    out.push_back(rest);
    for (std::size_t j = 0; j < wide.size(); ++j)  // a stretch ending with pass 0
      if (!done[j] && wide[j].s1 <= rest.s1 + 1e-9) stretch(j);
  }
  for (std::size_t j = 0; j < wide.size(); ++j)
    if (!done[j]) stretch(j);
  return out;
}

// Pen travel (down and up) of drawing `paths` one after the other.
double motion_mm(const std::vector<Polyline>& paths) {
  double mm = 0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (std::size_t j = 1; j < paths[i].size(); ++j) mm += distance(paths[i][j - 1], paths[i][j]);
    if (i > 0) mm += distance(paths[i - 1].back(), paths[i].front());
  }
  return mm;
}

struct PolylineSink {
  std::vector<Polyline>& out;
  void begin() { out.emplace_back(); }
  void point(Vec2 v) { out.back().push_back(v); }
  void end() {}
};

// The sweep order chained as chain_passes() chains passes: each piece oriented toward where
// the chain stopped, joined while the move stays inside the mark.
std::vector<Polyline> chain_sweep(const Spine& sp, double w_max, double nib, int passes_option) {
  const pass_core::SpineView view{sp.p.data(), sp.w.data(), sp.s.data(), sp.p.size()};
  std::vector<Polyline> out;
  PolylineSink sink{out};
  pass_core::Chain chain;
  for (Piece& p : sweep_pieces(sp, w_max, nib, passes_option)) {
    if (p.points.size() < 2) continue;
    pass_core::Piece one{0, p.points.size(), p.s0, p.s1};
    pass_core::PassPieces pp{p.points.data(), p.points.size(), &one, 1};
    pp.point_count = p.points.size(), pp.piece_count = 1;
    chain.pass(view, pp, w_max, nib, sink);
  }
  chain.finish(sink);
  return out;
}

}  // namespace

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
  PolylineSink sink{out};
  // Sized to pass_core's bounds, so no pass can overflow.
  pass_core::chain_passes(
      view, w_max, nib, passes_option,
      {offsets.data(), f.data(), q.data(), {dir.data(), seg.data(), arc.data()}}, pp, sink,
      mark.passes_follow_width);
  if (mark.passes_follow_width && pass_count(w_max, nib, passes_option) > 1) {
    std::vector<Polyline> sweep = chain_sweep(sp, w_max, nib, passes_option);
    if (motion_mm(sweep) < motion_mm(out)) return sweep;
  }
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
