// Choppiness and opacity (paper Section 8.3; docs/engine.md, "Choppiness and soft masks"): each
// piece the emitter hands out is cut into dashes. Placement never sees either: streamlines are
// traced and clipped as without them, so c = 0 and opacity 1 give the paper's marks and other
// values cut those very marks.
//
// Choppiness breaks: a piece of length L with choppiness c(s) along it gets breaks where the
// integral of q(s) / L, q = c / (1 - c), crosses j + h_j (j = 0, 1, ...; h_j uniform in [0, 1)
// from a hash of the piece's serial number and j). With c constant that is c / (1 - c) breaks
// on average, so 1 / (1 - c) dashes of mean length (1 - c) L; each break lies uniformly in its
// unit of the integral, independently of every other piece, so neighbouring marks break at
// unrelated places (no seam). Each break opens a gap of one spacing there, and the widths
// of the whole piece are scaled by L / (total dash length): the ink per unit area (the blurred
// tone) stays the continuous mark's.
//
// Opacity (a soft mask's fade): ink only where frac(s / P + phase) < opacity(s), P twice the
// shape's smallest spacing, the phase per piece from the same hash, each dash end the fade
// makes pulled in by a round nib's reach. The ink per unit length is the opacity, at full
// width: a real nib cannot draw thinner than itself, so width cannot carry
// a fade to white, and a spacing that grows along the marks packs tighter than asked
// (docs/tone.md, "Refinement").
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine_internal.hpp"
#include "floor_int.hpp"

namespace burin::core::engine {

namespace {
// A gap as wide as the space between the marks reads as a break (a round nib's ends take w of
// it back: half the spacing showed 0.55 mm of paper at 0.45 mm widths, hardly a break) and
// costs 2 % of an 84 mm mark's ink per break, which the widths give back.
constexpr double kGapFraction = 1.0;
// The fade's period in smallest spacings: the tone metric's blur (sigma >= 1.5 spacings)
// leaves exp(-2 pi^2 (1.5 / 2)^2) ~ 1e-5 of its ripple.
constexpr double kFadePeriod = 2;
// A piece whose gaps would take more than a third of its ink stays whole: its dashes would
// need widths over 1.5 x the field's to keep the tone (a stub barely longer than its gap).
constexpr double kMaxWidthScale = 1.5;

// lowbias32 (Wellons): a 32-bit mix with no state, the same on the host and the firmware.
std::uint32_t mix(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// Uniform in [0, 1) for draw j of piece `serial`.
double phase(std::uint32_t serial, std::uint32_t j) {
  return double(mix(mix(serial) ^ (j * 0x9e3779b9u + 0x632be5abu)) >> 8) * (1.0 / 16777216.0);
}

double seg_len(const MarkPoint& a, const MarkPoint& b) {
  return std::hypot(b.x - a.x, b.y - a.y);
}

double arc_length(const MarkPoint* p, std::size_t first, std::size_t last) {
  double total = 0;
  for (std::size_t i = first; i < last; ++i) total += seg_len(p[i], p[i + 1]);
  return total;
}

Vec2 mid(const MarkPoint& a, const MarkPoint& b) {
  return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
}
}  // namespace

double Engine::grid_at(const GridValues& g, Vec2 p, double lo, double hi) const {
  // Bilinear between cell centres, clamped to the grid: artistic controls, so barriers and
  // dead cells do not disqualify cells here as they do for the paper's three fields.
  const int cols = shape_.cols, rows = shape_.rows;
  const double u = std::clamp((p.x - shape_.bbox.x0) / shape_.cell_w() - 0.5, 0.0, cols - 1.0);
  const double v = std::clamp((p.y - shape_.bbox.y0) / shape_.cell_h() - 0.5, 0.0, rows - 1.0);
  const int c0 = int(u), r0 = int(v);
  const int c1 = std::min(c0 + 1, cols - 1), r1 = std::min(r0 + 1, rows - 1);
  const double fx = u - c0, fy = v - r0;
  auto at = [&](int c, int r) { return g[std::size_t(r) * std::size_t(cols) + std::size_t(c)]; };
  const double top = at(c0, r0) + (at(c1, r0) - at(c0, r0)) * fx;
  const double bottom = at(c0, r1) + (at(c1, r1) - at(c0, r1)) * fx;
  return std::clamp(top + (bottom - top) * fy, lo, hi);
}

template <class Dash>
void Engine::chop_dashes(std::size_t first, std::size_t last, double total, Dash&& dash) const {
  std::uint32_t j = 0;
  double target = phase(chop_serial_, 0);
  double u = 0, s = 0, start = 0;  // integral so far, arc length at point i, the dash's start
  for (std::size_t i = first; i < last; ++i) {
    const MarkPoint &a = points_[i], &b = points_[i + 1];
    const double len = seg_len(a, b);
    const double c = grid_at(shape_.choppiness, mid(a, b), 0.0, kMaxChoppiness);
    const double du = c / (1 - c) * len / total;
    // At most 9 breaks per unit of the integral (c <= 0.9), whose whole is at most 9.
    while (du > 0 && u + du >= target) {
      const double t = (target - u) / du;
      const MarkPoint m = lerp_point(a, b, t);
      const FieldSample f = sampler_.sample_scalars({m.x, m.y});
      const double gap = kGapFraction * (f.valid ? f.spacing : plan_.min_spacing);
      const double at = s + t * len;
      if (at - gap / 2 > start) dash(start, at - gap / 2);
      start = std::max(start, at + gap / 2);
      ++j;
      target = j + phase(chop_serial_, j);
    }
    u += du;
    s += len;
  }
  if (total > start) dash(start, total);
}

void Engine::emit_between(std::size_t first, std::size_t last, double a, double b, bool faded) {
  // The slots holding the dash's ends get the interpolated ends for the call (restored after),
  // as the mask clip does.
  std::size_t ia = first, ib = last - 1;
  double ta = 0, tb = 1, s = 0;
  bool found_a = !(a > 0);
  for (std::size_t i = first; i < last; ++i) {
    const double len = seg_len(points_[i], points_[i + 1]);
    if (!found_a && a < s + len) {
      ia = i;
      ta = (a - s) / len;
      found_a = true;
    }
    if (found_a && b < s + len) {
      ib = i;
      tb = (b - s) / len;
      break;
    }
    s += len;
  }
  const MarkPoint pa = lerp_point(points_[ia], points_[ia + 1], ta);
  const MarkPoint pb = lerp_point(points_[ib], points_[ib + 1], tb);
  const MarkPoint saved_a = points_[ia], saved_b = points_[ib + 1];
  if (ta > 0) points_[ia] = pa;
  if (tb < 1) points_[ib + 1] = pb;
  bool inked = false;
  for (std::size_t i = ia; i <= ib + 1 && !inked; ++i) inked = points_[i].width > 0;
  if (inked) faded ? emit_mark(ia, ib + 1) : emit_view(ia, ib + 1);
  points_[ia] = saved_a;
  points_[ib + 1] = saved_b;
}

void Engine::emit_chopped(std::size_t first, std::size_t last) {
  const double total = arc_length(points_, first, last);
  double inked = 0;
  if (total > 0) chop_dashes(first, last, total, [&](double a, double b) { inked += b - a; });
  if (!(inked > 0) || inked >= total || total > kMaxWidthScale * inked) {  // unbroken, a stub
    emit_view(first, last);
    ++chop_serial_;
    return;
  }
  // The gaps' ink goes into the dashes' width (undone after the calls: a later piece of the
  // streamline may read the slot it starts in).
  const double scale = total / inked;
  for (std::size_t i = first; i <= last; ++i) points_[i].width *= scale;
  chop_dashes(first, last, total,
              [&](double a, double b) { emit_between(first, last, a, b, false); });
  for (std::size_t i = first; i <= last; ++i) points_[i].width /= scale;
  ++chop_serial_;
}

void Engine::emit_faded(std::size_t first, std::size_t last) {
  const double period = kFadePeriod * plan_.min_spacing;
  const double total = arc_length(points_, first, last);
  double phi = phase(fade_serial_++, 0);   // in periods
  double s = 0, start = 0, start_cap = 0;  // arc length at point i, the ink run's start
  bool in = false;
  for (std::size_t i = first; i < last; ++i) {
    const MarkPoint &a = points_[i], &b = points_[i + 1];
    const double len = seg_len(a, b);
    const double f = grid_at(shape_.opacity, mid(a, b), 0.0, 1.0);
    // A round nib inks w / 2 past each end of a dash (pi w^2 / 8 of area): each end the fade
    // makes is pulled in by pi w / 8, so a dash inks f P w a period, as its share of a mark.
    const double cap = std::numbers::pi / 16 * (a.width + b.width);
    const double end = phi + len / period;
    // Ink where frac(phi) < f: on at whole periods, off f into each. The state is carried, not
    // recomputed from phi, so a toggle that rounds onto its own threshold cannot repeat.
    int k = floor_int(phi);
    bool ink = f >= 1 || (f > 0 && phi - k < f);
    double at = phi;
    for (;;) {
      if (ink != in) {
        const double where = s + (at - phi) * period;
        if (in && where - cap > start + start_cap)
          emit_between(first, last, start + start_cap, where - cap, true);
        start = where;
        start_cap = where > 0 ? cap : 0;
        in = ink;
      }
      if (f >= 1 || f <= 0) break;
      const double next = ink ? k + f : k + 1.0;
      if (!(next < end)) break;
      at = next;
      if (!ink) ++k;
      ink = !ink;
    }
    phi = end;
    s += len;
  }
  if (in && total > start + start_cap) emit_between(first, last, start + start_cap, total, true);
}

}  // namespace burin::core::engine
