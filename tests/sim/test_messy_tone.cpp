// Paper Section 8.3 on the plot (docs/engine.md, "Choppiness and soft masks"): a feathered
// shape's plot, blurred as the tone metric blurs (docs/tone.md), follows the feather's profile
// (its tone from 0 at the mask's edge to the shape's tone `feather` mm inside), and choppy
// marks plot the same ink as continuous ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tone_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

constexpr double kX0 = 20, kY0 = 20, kX1 = 120, kY1 = 120;  // the square on A4, mm
constexpr double kTone = 0.4, kFeather = 12;                // mm

std::string scene(bool feather) {
  return R"({"burin":1,"canvas":{"width":210,"height":297},"shapes":[{"name":"soft","mask":[[[20,20],[120,20],[120,120],[20,120]]],"width":0.3,"spacing":2,"direction":30,"ops":[{"op":"tone","value":0.4,"cell":1})" +
         std::string(feather ? R"(,{"op":"feather","width":12})" : "") + "]}]}";
}

double depth(double x, double y) {
  return std::min({x - kX0, kX1 - x, y - kY0, kY1 - y});
}

// The feather's profile as a picture: kTone x clamp(depth / kFeather, 0, 1), 0.1 mm pixels.
GreyImage profile() {
  const int n = 1000;
  GreyImage g{n, n, {}};
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double x = kX0 + (c + 0.5) * 0.1, y = kY0 + (r + 0.5) * 0.1;
      g.darkness.push_back(kTone * std::clamp(depth(x, y) / kFeather, 0.0, 1.0));
    }
  return g;
}

struct Fit {
  double band = 0, whole = 0;  // MAE over the feather band, over the whole square
};

// Both pictures blurred by the metric's sigma; MAE over the pixels whose centres lie in the
// square within kFeather of its edge (the band) and over all of the square. Prints the mean
// tone per millimetre of depth.
Fit fit(const tone_test::TonePlot& plot, const char* label) {
  sim::TonePicture p = plot.picture;
  sim::TonePicture t = sim::target_picture(profile(), {kX0, kY0, kX1, kY1}, p.width, p.height, 10);
  sim::blur(p, plot.sigma);
  sim::blur(t, plot.sigma);
  double band = 0, whole = 0;
  std::size_t nb = 0, nw = 0;
  double by_mm[20] = {}, want_mm[20] = {};
  std::size_t n_mm[20] = {};
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const double d = depth((x + 0.5) / 10, (y + 0.5) / 10);
      if (d < 0) continue;
      const std::size_t i = std::size_t(y) * std::size_t(p.width) + std::size_t(x);
      const double e = std::fabs(p.tone[i] - t.tone[i]);
      whole += e;
      ++nw;
      if (d <= kFeather) band += e, ++nb;
      if (d < 20) {
        by_mm[int(d)] += p.tone[i];
        want_mm[int(d)] += t.tone[i];
        ++n_mm[int(d)];
      }
    }
  std::printf("%s: sigma %.2f mm, MAE band %.4f, whole %.4f; depth mm: plotted / wanted\n", label,
              plot.sigma, band / double(nb), whole / double(nw));
  for (int k = 0; k < 20; k += 2)
    std::printf("  %2d: %.3f / %.3f\n", k, by_mm[k] / double(n_mm[k]),
                want_mm[k] / double(n_mm[k]));
  return {band / double(nb), whole / double(nw)};
}

TEST(SoftMask, BlurredToneFollowsTheFeather) {
  const tone_test::TonePlot plot = tone_test::plot_tone(scene(true));
  const Fit f = fit(plot, "feathered");
  RecordProperty("mae_band", std::to_string(f.band));
  EXPECT_LE(f.band, 0.05);
  EXPECT_LE(f.whole, 0.05);
}

// Control: the same square with a hard mask is far from the profile in the band, so the fit
// above is the feather's doing.
TEST(SoftMask, AHardMaskMissesTheProfile) {
  const Fit f = fit(tone_test::plot_tone(scene(false)), "hard");
  EXPECT_GT(f.band, 0.1);
}

// Choppiness keeps the plotted ink: the mean raster darkness of the square at c = 0.2 and 0.5
// within 5 % of c = 0's (the dashes' widths make up for the gaps, docs/engine.md).
TEST(Choppiness, PlottedInkStaysThatOfContinuousMarks) {
  auto mean_tone = [](const std::string& choppiness) {
    const tone_test::TonePlot plot = tone_test::plot_tone(
        R"({"burin":1,"canvas":{"width":210,"height":297},"shapes":[{"name":"c","mask":[[[20,20],[120,20],[120,120],[20,120]]],"width":0.45,"spacing":2,"direction":15)" +
        choppiness + "}]}");
    double sum = 0;
    std::size_t n = 0;
    for (int y = 200; y < 1200; ++y)
      for (int x = 200; x < 1200; ++x, ++n)
        sum += plot.picture.tone[std::size_t(y) * std::size_t(plot.picture.width) + std::size_t(x)];
    return sum / double(n);
  };
  const double base = mean_tone("");
  for (const char* c : {"0.2", "0.5"}) {
    const double t = mean_tone(std::string(R"(,"choppiness":)") + c);
    std::printf("choppiness %s: plotted ink %.4f against %.4f continuous (ratio %.4f)\n", c, t,
                base, t / base);
    EXPECT_NEAR(t / base, 1, 0.05) << c;
  }
}

}  // namespace
}  // namespace burin
