// The coverage model's drawn width (burin/core/tone.hpp) against the passes the planner really
// draws: a straight mark whose width ramps from 0 to w_max, cut across at many places, the ink
// there being the union of the nib-wide passes that cross the cut.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "burin/core/tone.hpp"
#include "burin/gcode/passes.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

// Union length of [y - nib/2, y + nib/2] over the passes crossing x = at.
double ink_across(const std::vector<std::pair<int, Polyline>>& pieces, double at, double nib) {
  std::vector<std::pair<double, double>> spans;
  for (const auto& piece : pieces) {
    const Polyline& p = piece.second;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const double lo = std::min(p[i].x, p[i + 1].x), hi = std::max(p[i].x, p[i + 1].x);
      if (!(lo <= at && at < hi)) continue;
      const double t = (at - p[i].x) / (p[i + 1].x - p[i].x);
      const double y = p[i].y + (p[i + 1].y - p[i].y) * t;
      spans.emplace_back(y - nib / 2, y + nib / 2);
    }
  }
  std::sort(spans.begin(), spans.end());
  double total = 0, reach = -1e300;
  for (const auto& [a, b] : spans) {
    total += std::max(0.0, b - std::max(a, reach));
    reach = std::max(reach, b);
  }
  return total;
}

TEST(TonePasses, ModelDrawnWidthMatchesThePlannedPasses) {
  for (double nib : {0.3, 0.5}) {
    for (double w_max : {0.25, 0.8, 1.2, 1.9}) {
      Mark m;
      const double length = 40;
      for (int i = 0; i <= 400; ++i) m.points.push_back({length * i / 400, 10, w_max * i / 400});
      const auto pieces = mark_pass_pieces(m, nib, 0);
      const tone::Pen pen{nib, 0};
      int compared = 0;
      for (double x = 0.013; x < length - 0.05; x += 0.0917) {
        const double w = w_max * x / length;
        // Away from a step of the model (where a pass starts), the two must agree exactly.
        const double dw = 0.01;
        if (std::abs(tone::drawn_width(w - dw, w_max, pen) -
                     tone::drawn_width(w + dw, w_max, pen)) > 1e-9)
          continue;
        EXPECT_NEAR(ink_across(pieces, x, nib), tone::drawn_width(w, w_max, pen), 1e-6)
            << "nib " << nib << " w_max " << w_max << " x " << x;
        ++compared;
      }
      EXPECT_GT(compared, 300);
    }
  }
}

// Passes that follow the local width (docs/planning.md, tone shapes): along a mark whose width
// ramps from 0 to w_max, the ink across is max(w, nib) everywhere (no steps), the model says
// the same, no more passes cross a cut than the fewest nib-wide passes that can cover the local
// width, and the mark is still one pen-down path.
TEST(TonePasses, PassesThatFollowTheWidthInkTheLocalWidth) {
  for (double nib : {0.3, 0.5}) {
    for (double w_max : {0.25, 0.8, 1.2, 1.9, 3.1}) {
      Mark m;
      m.passes_follow_width = true;
      const double length = 40;
      for (int i = 0; i <= 400; ++i) m.points.push_back({length * i / 400, 10, w_max * i / 400});
      const auto pieces = mark_pass_pieces(m, nib, 0);
      const tone::Pen pen{nib, 0, true};
      int compared = 0;
      for (double x = 0.013; x < length - 0.05; x += 0.0917, ++compared) {
        const double w = w_max * x / length;
        const double ink = ink_across(pieces, x, nib);
        // Offsets are linear between spine points, the kink where w = nib within one segment.
        const double tolerance = std::abs(w - nib) < w_max / 200 ? 0.01 : 1e-6;
        EXPECT_NEAR(ink, std::max(w, nib), tolerance)
            << "nib " << nib << " w_max " << w_max << " x " << x;
        EXPECT_NEAR(tone::drawn_width(w, w_max, pen), std::max(w, nib), 1e-9) << w;
        int crossing = 0;
        for (const auto& piece : pieces)
          for (std::size_t i = 0; i + 1 < piece.second.size(); ++i)
            crossing += piece.second[i].x <= x && x < piece.second[i + 1].x;
        const int fewest = std::max(1, int(std::ceil(w / nib - 1e-9)));
        EXPECT_LE(crossing, fewest) << "nib " << nib << " w_max " << w_max << " w " << w;
      }
      EXPECT_GT(compared, 400);
      EXPECT_EQ(mark_passes(m, nib, 0).size(), 1u) << "nib " << nib << " w_max " << w_max;
    }
  }
}

double length_mm(const Polyline& p) {
  double mm = 0;
  for (std::size_t i = 1; i < p.size(); ++i) mm += distance(p[i - 1], p[i]);
  return mm;
}

// A follow-width mark 100 mm long, wide (two passes) in three 10 mm stretches, straight or
// bent along a 50 mm radius: each stretch's passes are drawn before the pen moves on
// (docs/planning.md), not pass 0 along the whole mark and then the other edge's pieces all the
// way back. Straight, both are one pen-down path, but the way back retraces the whole mark:
// 191 mm of pen travel against 162. Bent, the way back cannot stay down across the narrow
// stretches: 88 mm of hops against 46. Every piece of every pass is still drawn.
TEST(TonePasses, FollowWidthPassesAreDrawnStretchByStretch) {
  for (bool bent : {false, true}) {
    Mark m;
    m.passes_follow_width = true;
    for (int i = 0; i <= 1000; ++i) {
      const double x = 0.1 * i, a = x / 100 * 3.0;
      const bool wide = (x >= 10 && x <= 20) || (x >= 40 && x <= 50) || (x >= 70 && x <= 80);
      const double px = bent ? 50 * std::sin(a) : x, py = bent ? 60 - 50 * std::cos(a) : 10;
      m.points.push_back({px, py, wide ? 0.6 : 0.2});
    }
    const double nib = 0.3;
    const std::vector<Polyline> paths = mark_passes(m, nib, 0);
    double drawn = 0, inked = 0, hops = 0;
    for (std::size_t i = 0; i < paths.size(); ++i) {
      drawn += length_mm(paths[i]);
      if (i > 0) hops += distance(paths[i - 1].back(), paths[i].front());
    }
    for (const auto& piece : mark_pass_pieces(m, nib, 0)) inked += length_mm(piece.second);
    EXPECT_GE(drawn, inked - 1e-6) << bent;
    if (bent)
      EXPECT_LT(hops, 60.0);
    else
      EXPECT_LT(drawn + hops, 175.0);
  }
}

// The same mark without the flag keeps the widest-point passes: between steps the ink stays
// below the width (the reason tone shapes follow the width, docs/tone.md).
TEST(TonePasses, WidestPointPassesInkLessThanTheWidthBetweenSteps) {
  Mark m;
  for (int i = 0; i <= 400; ++i) m.points.push_back({40.0 * i / 400, 10, 1.2 * i / 400});
  const double nib = 0.3, x = 30, w = 1.2 * x / 40;  // 0.9 mm wide, 4 passes at the widest
  EXPECT_LT(ink_across(mark_pass_pieces(m, nib, 0), x, nib), w - 0.1);
  m.passes_follow_width = true;
  EXPECT_NEAR(ink_across(mark_pass_pieces(m, nib, 0), x, nib), w, 1e-6);
}

}  // namespace
}  // namespace burin::gcode
