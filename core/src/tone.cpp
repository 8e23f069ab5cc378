// The coverage model and its inverse (burin/core/tone.hpp).
#include "burin/core/tone.hpp"

#include <algorithm>
#include <cmath>

#include "burin/base/pass_width.hpp"

namespace burin::core::tone {

double drawn_width(double w, double w_max, const Pen& pen) {
  if (!(w > 0)) return 0;
  const double nib = pen.nib;
  w_max = std::max(w_max, w);
  const int n = pass_core::pass_count(w_max, nib, pen.passes);
  // Pass offsets grow with k (the centre pass only shrinks toward the spine, staying between
  // its neighbours), so the drawn nib intervals are met in order and merge in one sweep.
  double covered = 0, hi = -1e300;
  for (int k = 0; k < n; ++k) {
    double offset = 0, f = 0;
    const bool centre = pen.follow_width ? k == 0 : k == (n - 1) / 2;
    if (pen.follow_width)
      pass_core::follow_point(k, n, w, nib, offset, f);
    else
      pass_core::pass_point(pass_core::pass_offset(k, n, w_max, nib), w, centre, nib, offset, f);
    // The planner's clip tolerance (pass_core::clip_pass): passes exactly touching the outline
    // are drawn, a follow-width pass only beyond its threshold.
    if ((centre || pen.follow_width) ? !(f > 1e-12) : f < -1e-12) continue;
    const double a = offset - nib / 2, b = offset + nib / 2;
    covered += std::max(0.0, b - std::max(a, hi));
    hi = std::max(hi, b);
  }
  return covered;
}

double layer_coverage(double d, double s) {
  if (!(d > 0) || !(s > 0)) return 0;
  return std::min(1.0, kPacking * d / s);
}

double stacked_coverage(double c, int layers) {
  if (layers <= 0) return 0;
  return 1 - std::pow(1 - std::clamp(c, 0.0, 1.0), layers);
}

Settings resolved(const Settings& in) {
  Settings s = in;
  const double nib = s.pen.nib;
  if (!(s.width > 0)) s.width = nib;
  if (!(s.max_width > 0)) s.max_width = 4 * nib;
  if (!(s.spacing > 0)) s.spacing = 4 * nib;
  if (!(s.max_spacing > 0)) s.max_spacing = 20 * nib;
  s.max_layers = std::max(1, s.max_layers);
  s.layer_switch = std::clamp(s.layer_switch, 0.05, 1.0);
  return s;
}

int layers_for(double tone, const Settings& in) {
  const Settings s = resolved(in);
  tone = std::clamp(tone, 0.0, 1.0);
  if (tone <= s.white) return 0;
  for (int n = 1; n < s.max_layers; ++n)
    if (1 - std::pow(1 - tone, 1.0 / n) <= s.layer_switch) return n;
  return s.max_layers;
}

namespace {

// Uniform marks: a mark as wide as the cell asks is drawn with all its passes.
double uniform_drawn(double w, const Pen& pen) {
  return drawn_width(w, w, pen);
}

}  // namespace

Hatch hatch_for(double tone, const Settings& in) {
  const Settings s = resolved(in);
  Hatch h;
  h.layers = layers_for(tone, s);
  h.spacing = s.max_spacing;
  if (h.layers == 0) return h;
  const double c = 1 - std::pow(1 - std::clamp(tone, 0.0, 1.0), 1.0 / h.layers);
  if (s.drive == Drive::width) {
    // Fixed spacing; the width carries the tone down to one nib. A real pen draws no thinner:
    // below that the marks stay a nib wide and the spacing carries the tone, as in the spacing
    // drive (else light tones, and each layer where it comes in, overshoot to nib / spacing).
    h.spacing = s.spacing;
    h.width = std::min(s.max_width, c * s.spacing / kPacking);
    if (h.width >= s.pen.nib) return h;
  }
  h.width = s.drive == Drive::both    ? s.pen.nib + (s.max_width - s.pen.nib) * c
            : s.drive == Drive::width ? s.pen.nib
                                      : s.width;
  const double d = uniform_drawn(h.width, s.pen);
  const double min_spacing = s.min_spacing > 0 ? s.min_spacing : d;
  const double spacing = kPacking * d / c;
  h.spacing = std::clamp(spacing, min_spacing, s.max_spacing);
  // Lighter than the sparsest hatching can show: the marks taper to 0 toward white.
  if (spacing > s.max_spacing) h.width *= s.max_spacing / spacing;
  return h;
}

double coverage_of(const Hatch& h, const Settings& in) {
  const Settings s = resolved(in);
  if (h.layers <= 0 || !(h.width > 0)) return 0;
  return stacked_coverage(layer_coverage(uniform_drawn(h.width, s.pen), h.spacing), h.layers);
}

}  // namespace burin::core::tone
