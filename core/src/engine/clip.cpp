// Handing finished streamlines to the sink, clipped geometrically to the mask (even-odd,
// nested curves): a plotter has no stencil buffer. Each piece inside the mask goes out with
// its cut points interpolated (position and width). The streamline buffer is reused: the
// points just outside a piece are overwritten with the cut points for the call and restored.
#include "engine_internal.hpp"

namespace burin::engine {

namespace {
MarkPoint lerp(const MarkPoint& a, const MarkPoint& b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.width + (b.width - a.width) * t};
}
}  // namespace

void Engine::emit_range(std::size_t first, std::size_t last) {
  if (last <= first) return;
  bool moved = false;
  for (std::size_t i = first + 1; i <= last && !moved; ++i)
    moved = points_[i].x != points_[first].x || points_[i].y != points_[first].y;
  if (!moved) return;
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
      const MarkPoint cut = lerp(a, b, t);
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

}  // namespace burin::engine
