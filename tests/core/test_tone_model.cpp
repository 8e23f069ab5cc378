// The coverage model and its inverse (burin/core/tone.hpp): properties that follow from the pass
// geometry and from what the inverse promises, not values copied from the implementation.
#include <gtest/gtest.h>

#include <cmath>

#include "burin/core/tone.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::core::tone {
namespace {

TEST(ToneModel, UniformMarkDrawsItsWidthOrOneNib) {
  const Pen pen{0.3, 0};
  // Auto passes are at most a nib apart, so they overlap and span exactly the mark's width.
  for (double w : {0.05, 0.2, 0.3, 0.45, 0.61, 0.9, 1.2, 2.05})
    EXPECT_NEAR(drawn_width(w, w, pen), std::max(w, 0.3), 1e-9) << w;
  EXPECT_EQ(drawn_width(0, 1, pen), 0);
  EXPECT_EQ(drawn_width(-1, 1, pen), 0);
}

TEST(ToneModel, TaperedMarkDropsOuterPassesInSteps) {
  const Pen pen{0.3, 0};
  const double w_max = 1.2;  // four passes 0.3 apart
  double last = 0;
  int steps = 0;
  for (double w = 0.001; w <= w_max + 1e-9; w += 0.001) {
    const double d = drawn_width(w, w_max, pen);
    EXPECT_GE(d, last - 1e-12) << w;             // never less ink for a wider mark
    EXPECT_LE(d, std::max(w, 0.3) + 1e-9) << w;  // passes stay inside the outline
    EXPECT_GE(d, 0.3 - 1e-12) << w;              // the centre pass is always there
    steps += d > last + 1e-6 && last > 0;
    last = d;
  }
  EXPECT_GE(steps, 2);  // the outer passes come in one (or a pair) at a time
  EXPECT_NEAR(last, w_max, 1e-9);
}

TEST(ToneModel, FixedPassCountIsHonoured) {
  // Three passes of a 0.3 nib over a 0.45 mark: offsets +-0.075, all inside, union 0.45.
  EXPECT_NEAR(drawn_width(0.45, 0.45, Pen{0.3, 3}), 0.45, 1e-9);
  // One pass: a nib, whatever the width.
  EXPECT_NEAR(drawn_width(1.0, 1.0, Pen{0.3, 1}), 0.3, 1e-9);
}

TEST(ToneModel, LayerAndStackCoverage) {
  EXPECT_NEAR(layer_coverage(0.3, 3.0), kPacking * 0.1, 1e-12);
  EXPECT_EQ(layer_coverage(0.3, 0.1), 1.0);
  EXPECT_EQ(layer_coverage(0, 1), 0.0);
  // Two crossing layers of 1/2: a quarter of the paper is under both.
  EXPECT_NEAR(stacked_coverage(0.5, 2), 0.75, 1e-12);
  EXPECT_EQ(stacked_coverage(0.5, 0), 0.0);
}

Settings settings_for(Drive drive) {
  Settings s;
  s.drive = drive;
  return s;
}

TEST(ToneModel, InverseReachesEveryToneItCan) {
  for (Drive drive : {Drive::spacing, Drive::width, Drive::both}) {
    const Settings s = resolved(settings_for(drive));
    for (double t = 0.01; t <= 1.0 + 1e-9; t += 0.01) {
      const Hatch h = hatch_for(t, s);
      ASSERT_GT(h.layers, 0) << t;
      ASSERT_GE(h.spacing, 0.05);
      const bool clamped = h.spacing >= s.max_spacing - 1e-12 ||
                           (drive == Drive::width && h.width >= s.max_width - 1e-12);
      if (clamped) continue;
      EXPECT_NEAR(coverage_of(h, s), t, 1e-9) << int(drive) << " t=" << t;
    }
  }
}

TEST(ToneModel, SpacingDriveCoversAllButTheLightestTones) {
  const Settings s = resolved(settings_for(Drive::spacing));
  const double lightest = layer_coverage(s.pen.nib, s.max_spacing);
  for (double t = lightest + 0.005; t <= 1.0; t += 0.005)
    EXPECT_NEAR(coverage_of(hatch_for(t, s), s), t, 1e-9) << t;
}

TEST(ToneModel, WhiteDrawsNothingAndMarksTaperTowardIt) {
  const Settings s = resolved(settings_for(Drive::spacing));
  EXPECT_EQ(hatch_for(0, s).layers, 0);
  EXPECT_EQ(hatch_for(0, s).width, 0);
  EXPECT_EQ(hatch_for(-0.5, s).width, 0);
  const double lightest = layer_coverage(s.pen.nib, s.max_spacing);
  double last = 0;
  for (double t = 0.005; t < lightest; t += 0.005) {
    const Hatch h = hatch_for(t, s);
    EXPECT_GT(h.width, last) << t;
    EXPECT_LT(h.width, s.pen.nib) << t;
    last = h.width;
  }
}

TEST(ToneModel, LayersAddedForDarkTonesWithoutAJumpInTone) {
  const Settings s = resolved(settings_for(Drive::spacing));
  int last = 0, switches = 0;
  for (double t = 0.001; t <= 1.0; t += 0.001) {
    const int n = layers_for(t, s);
    EXPECT_GE(n, last);
    if (n > last && last > 0) {
      // Bisect onto the switch and compare the tone just either side of it.
      double lo = t - 0.001, hi = t;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (layers_for(mid, s) == last ? lo : hi) = mid;
      }
      const Hatch a = hatch_for(lo, s), b = hatch_for(hi, s);
      EXPECT_EQ(b.layers, a.layers + 1);
      EXPECT_NEAR(coverage_of(a, s), coverage_of(b, s), 1e-9) << "switch at " << hi;
      EXPECT_GT(b.spacing, 1.2 * a.spacing);  // each layer really gets sparser
      ++switches;
    }
    if (n > 0 && n < s.max_layers) {
      const double per_layer = 1 - std::pow(1 - t, 1.0 / n);
      EXPECT_LE(per_layer, s.layer_switch + 1e-12) << t;
    }
    last = n;
  }
  EXPECT_EQ(switches, s.max_layers - 1);
  EXPECT_EQ(layers_for(1.0, s), s.max_layers);
}

}  // namespace
}  // namespace burin::core::tone
