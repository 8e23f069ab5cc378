// How many passes of a nib draw a mark and where each sits (docs/planning.md, "Width with a real
// pen"): the pure part of the pass maths, here in base because two modules need it — gcode's
// pass_core.hpp draws the passes, core's tone model (burin/core/tone.hpp) predicts the ink they
// lay down. No heap, no exceptions: the firmware compiles it too.
#pragma once
#include <algorithm>
#include <cmath>

namespace burin::pass_core {

inline int pass_count(double max_width, double nib_width, int passes_option) {
  if (passes_option > 0) return passes_option;
  if (!(nib_width > 0) || !(max_width > nib_width)) return 1;
  return std::max(1, int(std::ceil(max_width / nib_width - 1e-9)));
}

inline double pass_offset(int k, int n, double max_width, double nib_width) {
  if (n <= 1) return 0;
  const double spread = std::max(0.0, max_width - nib_width);
  return (k - (n - 1) / 2.0) * spread / (n - 1);
}

// One spine point of the pass at nominal offset o (mm) where the mark is w (mm) wide: the
// offset used there and the margin f, the pass being drawn where f >= 0 (the centre pass: where
// f = w > 0, its offset shrunk toward the spine so the nib stays inside while it can).
inline void pass_point(double o, double w, bool centre, double nib, double& offset, double& f) {
  if (centre) {
    const double room = std::max(0.0, (w - nib) / 2);
    offset = std::copysign(std::min(std::abs(o), room), o);
    f = w;
  } else {
    offset = o;
    f = w / 2 - std::abs(o) - nib / 2;
  }
}

// Passes that follow the local width (docs/planning.md, "Passes that follow the width"; tone
// shapes). Where the mark is w wide, with D = max(0, w - nib): pass 0 runs along one edge (ink
// edge on the mark's edge, offset -D/2) wherever w > 0 — on the spine where w <= nib; pass n-1
// along the other edge (+D/2) where w > nib; pass k in between at -D/2 + k nib where w > (k+1)
// nib, so it comes out from under pass n-1 and the passes tile the width edge to edge. The ink
// across is max(w, nib) wherever w > 0, and no more passes are drawn there than ceil(w / nib),
// the fewest nib-wide passes that can cover w. Offsets grow with k wherever a pass is drawn.
inline double follow_threshold(int k, int n, double nib) {
  if (k == 0) return 0;
  return k == n - 1 ? nib : (k + 1) * nib;
}

// The spine point of follow-width pass k of n where the mark is w wide: its offset, and the
// margin f = w - threshold (drawn where f > 0).
inline void follow_point(int k, int n, double w, double nib, double& offset, double& f) {
  const double half = n <= 1 ? 0.0 : 0.5 * std::max(0.0, w - nib);
  offset = k == 0 ? -half : k == n - 1 ? half : -half + k * nib;
  f = w - follow_threshold(k, n, nib);
}

}  // namespace burin::pass_core
