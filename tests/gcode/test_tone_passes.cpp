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

}  // namespace
}  // namespace burin::gcode
