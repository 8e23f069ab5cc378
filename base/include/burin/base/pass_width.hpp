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
// shapes): pass k of n sits at u_k (w - nib), u_k = (k - (n-1)/2) / (n-1), so the outer passes'
// ink edges meet the mark's edges wherever it is wider than the nib, and pass k is drawn only
// where the local width w exceeds follow_threshold(k, n, nib): the centre pass wherever w > 0,
// the outer two where w > nib, each other pass where the gap between the two passes around it
// (a bisection of the index range) would be wider than the nib. So every gap between drawn
// neighbours stays at most a nib and the ink across the mark is max(w, nib) where w > 0.
inline double follow_fraction(int k, int n) {
  return n <= 1 ? 0.0 : (k - (n - 1) / 2.0) / (n - 1);
}

inline double follow_threshold(int k, int n, double nib) {
  const int centre = (n - 1) / 2;
  if (k == centre) return 0;
  if (k == 0 || k == n - 1) return nib;
  int lo = k < centre ? 0 : centre, hi = k < centre ? centre : n - 1;
  for (;;) {
    const int mid = (lo + hi) / 2;
    // Interval [lo, hi] is split at mid once its gap (hi - lo) / (n - 1) (w - nib) > nib.
    if (k == mid) return nib + nib * (n - 1) / double(hi - lo);
    (k < mid ? hi : lo) = mid;
  }
}

// The spine point of follow-width pass k where the mark is w wide: its offset, and the margin
// f = w - threshold (drawn where f > 0).
inline void follow_point(int k, int n, double w, double nib, double& offset, double& f) {
  offset = follow_fraction(k, n) * std::max(0.0, w - nib);
  f = w - follow_threshold(k, n, nib);
}

}  // namespace burin::pass_core
