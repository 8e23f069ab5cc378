// Width with a real pen: a mark of width w(s) is drawn by n parallel passes of a nib of width p
// (docs/planning.md). n = max(1, ceil(w_max / p)) unless fixed; pass k sits at offset
//   o_k = (k - (n-1)/2) * (w_max - p) / (n-1)       (o_0 = 0 when n = 1)
// along the spine's normals and is drawn only where |o_k| + p/2 <= w(s)/2. The centre pass
// (k = floor((n-1)/2)) is drawn wherever w > 0, its offset shrinking to fit, so the taper
// shows: outer passes drop out toward the tips. Passes alternate direction (serpentine) and are
// chained into one pen-down path where the joining move stays inside the mark. The maths is
// pass_core.hpp's, shared with the firmware's G-code co-processor. A mark with
// passes_follow_width (tone shapes) has its passes placed from the local width instead, and is
// chained stretch by stretch where that moves the pen less (docs/planning.md).
#pragma once
#include <utility>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/core/mark.hpp"

namespace burin::gcode {

int pass_count(double max_width, double nib_width, int passes_option);
double pass_offset(int k, int n, double max_width, double nib_width);  // mm, signed

// One pen-down polyline per chain, in drawing order. A mark with one point gives one
// single-point path (a dot).
std::vector<Polyline> mark_passes(const core::Mark& mark, double nib_width, int passes_option);

// The same passes before chaining, in pass order: each drawn stretch with its pass index k, and
// whether the straight pen-down move from its end to the start of the next piece of the same
// pass (the first after the last: a closed mark's pass goes round) keeps its centre line inside
// the mark's outline.
struct RingPiece {
  int pass = 0;
  Polyline line;
  bool join_next = false;
};
std::vector<RingPiece> mark_ring_pieces(const core::Mark& mark, double nib_width,
                                        int passes_option);
// mark_ring_pieces() without the joins: (pass index k, drawn stretch).
std::vector<std::pair<int, Polyline>> mark_pass_pieces(const core::Mark& mark, double nib_width,
                                                       int passes_option);

// Polyline offset by `offset` mm along the left normals (per-vertex offsets), with the offset
// clamped to the local radius of curvature on the inner side and loops cut out.
Polyline offset_polyline(const Polyline& spine, const std::vector<double>& offsets);

// Douglas-Peucker; keeps the end points. If z is not empty it is thinned alongside.
void simplify_polyline(Polyline& points, std::vector<double>* z, double tolerance);
// The same in two steps, so passes that correspond point for point (a loop's) can keep the same
// points: which points Douglas-Peucker keeps, then keeping those (z alongside when not empty).
std::vector<char> simplify_keep(const Polyline& points, const std::vector<double>* z,
                                double tolerance);
void keep_points(Polyline& points, std::vector<double>* z, const std::vector<char>& keep);

}  // namespace burin::gcode
