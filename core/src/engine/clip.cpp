// Handing finished streamlines to the sink, clipped geometrically to the mask (even-odd,
// nested curves): a plotter has no stencil buffer. Each piece inside the mask goes out with
// its cut points interpolated (position and width). The streamline buffer is reused: the
// points just outside a piece are overwritten with the cut points for the call and restored.
// Before that, curved steps get a point on their arc (below), in the same buffer.
#include <algorithm>
#include <cmath>

#include "engine_internal.hpp"

namespace burin::core::engine {

namespace {
// A chord of length h across an arc of radius r lies h^2 / 8r inside it: 2.5 % of d_sep at
// r = 10 mm with h = d_sep = 2 mm, and the next mark out is that much closer to this one's
// chords than to its arc (vortex disc CV 0.007 -> 0.006). Steps sagging more than this fraction
// of d_sep (0.04 mm at d_sep 2, a pen plotter's step or two) get their arc's midpoint; at 0.01
// the A3 illustration grew by 31 % in points, at 0.02 by 2.6 %.
constexpr double kSagTolerance = 0.02;
// Beyond this turn per step (60 degrees) the field is not smooth there (a vortex centre, a
// tensor field's sign flip) and an arc through the two tangents would be a guess.
constexpr double kMaxTurnCos = 0.5;
// mm each side of a width-splitting barrier where a crossing mark's two widths are placed: a
// jump on paper (a tenth of a fine nib), still two distinct points at 4 decimals.
constexpr double kJumpGap = 0.01;
}  // namespace

bool Engine::arc_point(std::size_t i, std::size_t j, MarkPoint& out) const {
  // The cubic Hermite curve through both ends with the field's tangents (scaled by the chord),
  // at its middle: (a + b) / 2 + h (t_a - t_b) / 8, which is the arc's midpoint to second
  // order. Parallel fields give t_a == t_b exactly, so straight marks get nothing.
  const MarkPoint& a = points_[i];
  const MarkPoint& b = points_[j];
  const Vec2 c{b.x - a.x, b.y - a.y};
  const Vec2 ta = dot(dirs_[i], c) < 0 ? dirs_[i] * -1.0 : dirs_[i];
  const Vec2 tb = dot(dirs_[j], c) < 0 ? dirs_[j] * -1.0 : dirs_[j];
  if (dot(ta, tb) < kMaxTurnCos) return false;
  const Vec2 bulge = (ta - tb) * (std::sqrt(dot(c, c)) / 8);
  const double tol = kSagTolerance * std::min(spacing_[i], spacing_[j]);
  if (dot(bulge, bulge) <= tol * tol) return false;
  const Vec2 m = Vec2{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)} + bulge;
  if (!shape_.bbox.contains(m)) return false;
  const SegmentGrid* walls = barriers();
  if (walls != nullptr && (walls->blocked({a.x, a.y}, m) || walls->blocked(m, {b.x, b.y})))
    return false;
  out = {m.x, m.y, 0.5 * (a.width + b.width)};
  return true;
}

template <class Gen>
bool Engine::slot_in(std::size_t& lo, std::size_t& hi, Gen&& gen) {
  // In place: the points move towards one end of the buffer while new points are slotted in,
  // the write position staying ahead of the read position, so nothing unread is overwritten.
  // gen(i, ...) reads points i and i + 1 before either is overwritten.
  std::size_t extra = 0;
  MarkPoint m[2];
  for (std::size_t i = lo; i < hi; ++i) extra += std::size_t(gen(i, m));
  if (extra == 0) return true;
  // The carved window's ends are slots 0 and top_ (the whole buffer's unless it is capped).
  if (hi + extra <= top_) {  // upwards from the top end: read hi..lo, write downwards
    std::size_t w = hi + extra;
    for (std::size_t i = hi; i > lo; --i) {
      const MarkPoint b = points_[i];
      const int n = gen(i - 1, m);
      points_[w--] = b;
      for (int k = n - 1; k >= 0; --k) points_[w--] = m[k];
    }
    hi += extra;
    note_range(lo, hi);
    return true;  // w == lo: points_[lo] is where it was
  }
  if (lo >= extra) {  // downwards from the bottom end: read lo..hi, write upwards
    std::size_t w = lo - extra;
    for (std::size_t i = lo; i < hi; ++i) {
      const MarkPoint a = points_[i];
      const int n = gen(i, m);
      points_[w++] = a;
      for (int k = 0; k < n; ++k) points_[w++] = m[k];
    }
    lo -= extra;
    note_range(lo, hi);
    return true;  // w == hi
  }
  return false;
}

bool Engine::refine_arcs(std::size_t& lo, std::size_t& hi) {
  // Directions and spacings stay in their original slots (read by the original index).
  // Only a streamline with curved steps (RK4 taken) can have sagging chords: a straight one
  // turns less than 0.02 rad a step, a sag of h / 400.
  if (!curved_) return true;
  return slot_in(
      lo, hi, [&](std::size_t i, MarkPoint* out) { return arc_point(i, i + 1, out[0]) ? 1 : 0; });
}

int Engine::width_jump(std::size_t i, MarkPoint out[2]) const {
  // The mark crosses a barrier that splits the width: its width jumps there instead of ramping
  // over the step, each side keeping its own field's width (times the step's taper factor).
  const MarkPoint& a = points_[i];
  const MarkPoint& b = points_[i + 1];
  const Vec2 pa{a.x, a.y}, pb{b.x, b.y};
  std::uint32_t hit = 0;
  const double t = field_grid_.first_hit_where(
      pa, pb, hit, [&](std::uint32_t s) { return (field_bits_[s] & kSplitsWidth) != 0; });
  const double len = std::sqrt(dot(pb - pa, pb - pa));
  const double dt = kJumpGap / len;
  if (!(t - dt > 0) || !(t + dt < 1)) return 0;  // on an end point: the step itself jumps
  const FieldSample sa = sampler_.sample_scalars(pa), sb = sampler_.sample_scalars(pb);
  const Vec2 near = pa + (pb - pa) * (t - dt), far = pa + (pb - pa) * (t + dt);
  const FieldSample sn = sampler_.sample_scalars(near), sf = sampler_.sample_scalars(far);
  if (!sa.valid || !sb.valid || !sn.valid || !sf.valid) return 0;
  auto factor = [](double mark, double field) { return field > 0 ? mark / field : 1.0; };
  const double f = factor(a.width, sa.width) * (1 - t) + factor(b.width, sb.width) * t;
  out[0] = {near.x, near.y, f * sn.width};
  out[1] = {far.x, far.y, f * sf.width};
  return 2;
}

void Engine::taper_ends(std::size_t lo, std::size_t hi) {
  // Linear from 0 at the end over the taper length, measured along the mark.
  for (int end = 0; end < 2; ++end) {
    const double length = end_taper_[end];
    if (!(length > 0)) continue;
    const std::ptrdiff_t stepdir = end == 0 ? -1 : 1;
    std::size_t i = end == 0 ? hi : lo;
    double s = 0;
    for (;;) {
      points_[i].width *= std::min(1.0, s / length);
      if (s >= length || i == (end == 0 ? lo : hi)) break;
      const std::size_t j = std::size_t(std::ptrdiff_t(i) + stepdir);
      s += std::hypot(points_[j].x - points_[i].x, points_[j].y - points_[i].y);
      i = j;
    }
  }
}

void Engine::emit_range(std::size_t first, std::size_t last) {
  if (last <= first) return;
  bool moved = false;
  for (std::size_t i = first + 1; i <= last && !moved; ++i)
    moved = points_[i].x != points_[first].x || points_[i].y != points_[first].y;
  if (!moved) return;
  // A mark whose width is 0 all along (a crosshatch layer where the tone does not need it, a
  // width field of 0) lays no ink; the planner would read it as "no width data" and draw the
  // spine.
  bool inked = false;
  for (std::size_t i = first; i <= last && !inked; ++i) inked = points_[i].width > 0;
  if (!inked) return;
  if (shape_.choppiness.count > 0) {
    emit_chopped(first, last);
    return;
  }
  emit_view(first, last);
}

void Engine::emit_view(std::size_t first, std::size_t last) {
  if (shape_.opacity.count > 0)
    emit_faded(first, last);
  else
    emit_mark(first, last);
}

void Engine::emit_mark(std::size_t first, std::size_t last) {
  MarkView view;
  view.shape = shape_.name;
  view.shape_index = options_.shape_index;
  view.pen = shape_.pen;
  view.points = points_ + first;
  view.count = last - first + 1;
  ++stats_.marks;
  stats_.points += view.count;
  if (sink_->emit != nullptr) sink_->emit(sink_->context, view);
}

EngineStatus Engine::emit(std::size_t lo, std::size_t hi) {
  // A streamline filling more than two thirds of the buffer has no room for its arc points and
  // goes out as traced (the buffer holds 8 (W + H) / step points a side: a spiral, not a mark).
  refine_arcs(lo, hi);
  if (plan_.tapers) taper_ends(lo, hi);
  if (field_barriers() != nullptr)
    slot_in(lo, hi, [&](std::size_t i, MarkPoint* out) { return width_jump(i, out); });
  if (!options_.clip_to_mask || !mask_.has_mask()) {
    emit_range(lo, hi);
    return EngineStatus::ok;
  }
  int state = -1;
  bool open = false;       // a piece is in progress
  std::size_t start = lo;  // slot of the piece's first point
  bool start_cut = false;  // points_[start] is to be replaced by start_point
  MarkPoint start_point{};
  for (std::size_t i = lo; i < hi; ++i) {
    const MarkPoint a = points_[i], b = points_[i + 1];
    state = mask_.walk({a.x, a.y}, {b.x, b.y}, state, [&](double t, bool in) {
      const MarkPoint cut = lerp_point(a, b, t);
      if (in) {  // entering: the piece starts at the cut, in slot i
        open = true;
        start = i;
        start_cut = t > 0;
        start_point = cut;
        return;
      }
      if (!open) return;
      // Leaving: the piece is [start, i] plus the cut in slot i + 1.
      const MarkPoint saved_start = points_[start], saved_end = points_[i + 1];
      if (start_cut) points_[start] = start_point;
      points_[i + 1] = cut;
      emit_range(start, i + 1);
      points_[start] = saved_start;
      points_[i + 1] = saved_end;
      open = false;
    });
    if (state == -2) return EngineStatus::mask_too_complex;
  }
  if (open) {
    const MarkPoint saved = points_[start];
    if (start_cut) points_[start] = start_point;
    emit_range(start, hi);
    points_[start] = saved;
  }
  return EngineStatus::ok;
}

}  // namespace burin::core::engine
