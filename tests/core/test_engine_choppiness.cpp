// Choppiness (paper Section 8.3, docs/engine.md "Choppiness and soft masks"): marks cut into
// dashes of mean length (1 - c) x the continuous marks', the same ink, and breaks that do not
// line up between neighbours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "metrics.hpp"
#include "shape_builder.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::test {
namespace {

constexpr double kSpacing = 2, kDegrees = 15;

// Along and across the marks' direction (page coordinates, y down).
Vec2 along() {
  const double a = kDegrees * std::numbers::pi / 180;
  return {std::cos(a), -std::sin(a)};
}
Vec2 across() {
  const Vec2 d = along();
  return {-d.y, d.x};
}

double length_of(const Mark& m) {
  double s = 0;
  for (std::size_t i = 1; i < m.points.size(); ++i)
    s += std::hypot(m.points[i].x - m.points[i - 1].x, m.points[i].y - m.points[i - 1].y);
  return s;
}

// Ink: each segment's length times its mean width.
double ink(const std::vector<Mark>& marks) {
  double sum = 0;
  for (const Mark& m : marks)
    for (std::size_t i = 1; i < m.points.size(); ++i) {
      const MarkPoint &a = m.points[i - 1], &b = m.points[i];
      sum += std::hypot(b.x - a.x, b.y - a.y) * 0.5 * (a.width + b.width);
    }
  return sum;
}

double mean_length(const std::vector<Mark>& marks) {
  double sum = 0;
  for (const Mark& m : marks) sum += length_of(m);
  return sum / double(marks.size());
}

HatchingShape choppy_square(double c) {
  HatchingShape s = square_shape(100, 50, kSpacing, 0.5, kDegrees);
  if (c >= 0) s.choppiness = ScalarGrid(s.cols, s.rows, c);
  return s;
}

// The straight marks of the constant field as lines: each line's offset across the marks and
// its break positions along them (the centres of the gaps between consecutive dashes), lines
// in order across. Dashes within 0.5 mm across are one line.
struct Line {
  double offset = 0;
  std::vector<std::pair<double, double>> spans;
  std::vector<double> breaks;
  double relative(double along) const {
    return (along - spans.front().first) / (spans.back().second - spans.front().first);
  }
};
std::vector<Line> lines_of(const std::vector<Mark>& dashes) {
  std::vector<std::pair<double, std::pair<double, double>>> all;
  for (const Mark& m : dashes) {
    const Vec2 a{m.points.front().x, m.points.front().y}, b{m.points.back().x, m.points.back().y};
    const double s0 = dot(a, along()), s1 = dot(b, along());
    all.push_back({dot((a + b) * 0.5, across()), {std::min(s0, s1), std::max(s0, s1)}});
  }
  std::sort(all.begin(), all.end());
  std::vector<Line> lines;
  for (const auto& [o, span] : all) {
    if (lines.empty() || o - lines.back().offset > 0.5) lines.push_back({o, {}, {}});
    lines.back().spans.push_back(span);
  }
  for (Line& l : lines) {
    std::sort(l.spans.begin(), l.spans.end());
    for (std::size_t i = 1; i < l.spans.size(); ++i)
      l.breaks.push_back(0.5 * (l.spans[i - 1].second + l.spans[i].first));
  }
  return lines;
}

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

TEST(Choppiness, ZeroEverywhereGivesThePapersMarks) {
  const EngineResult plain = run_shape(choppy_square(-1));
  const EngineResult zero = run_shape(choppy_square(0));
  ASSERT_EQ(plain.marks.size(), zero.marks.size());
  for (std::size_t i = 0; i < plain.marks.size(); ++i) {
    ASSERT_EQ(plain.marks[i].points.size(), zero.marks[i].points.size());
    for (std::size_t k = 0; k < plain.marks[i].points.size(); ++k) {
      EXPECT_EQ(plain.marks[i].points[k].x, zero.marks[i].points[k].x);
      EXPECT_EQ(plain.marks[i].points[k].width, zero.marks[i].points[k].width);
    }
  }
}

TEST(Choppiness, DashesAreShorterByOneMinusCWithTheSameInkAndNoSeam) {
  for (Seeding seeding : {Seeding::neighbour, Seeding::grid, Seeding::line}) {
    const EngineResult base = run_shape(choppy_square(-1), seeding);
    ASSERT_EQ(base.run.status, EngineStatus::ok);
    const double len0 = mean_length(base.marks), ink0 = ink(base.marks);
    for (double c : {0.2, 0.5}) {
      const HatchingShape s = choppy_square(c);
      const EngineResult r = run_shape(s, seeding);
      ASSERT_EQ(r.run.status, EngineStatus::ok);
      const double ratio = mean_length(r.marks) / len0;
      const double ink_ratio = ink(r.marks) / ink0;
      // Neighbouring lines (one spacing apart across): the first breaks of both, and every
      // break against the nearest one of the next line.
      const std::vector<Line> lines = lines_of(r.marks);
      std::vector<double> x, y;
      std::size_t aligned = 0, tested = 0;
      for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
        const Line &line = lines[i], &next = lines[i + 1];
        if (std::fabs(next.offset - line.offset - kSpacing) > 0.25 * kSpacing) continue;
        for (double b : line.breaks) {
          ++tested;
          for (double n : next.breaks) {
            if (std::fabs(b - n) < kSpacing) {
              ++aligned;
              break;
            }
          }
        }
        if (line.breaks.empty() || next.breaks.empty()) continue;
        // Where along its line each break lies (0 .. 1): lines of different extents (the
        // square's corners) would correlate absolute positions without any seam.
        x.push_back(line.relative(line.breaks.front()));
        y.push_back(next.relative(next.breaks.front()));
      }
      const double r_xy = pearson(x, y);
      const double aligned_share = double(aligned) / double(tested);
      std::printf(
          "seeding %d c %.1f: %zu -> %zu marks, mean length %.2f -> %.2f mm (ratio %.3f, want "
          "%.2f), ink ratio %.4f, %zu breaks tested, %zu pairs, correlation %.3f, within one "
          "spacing %.3f\n",
          int(seeding), c, base.marks.size(), r.marks.size(), len0, mean_length(r.marks), ratio,
          1 - c, ink_ratio, tested, x.size(), r_xy, aligned_share);
      EXPECT_NEAR(ratio / (1 - c), 1, 0.10) << int(seeding) << " c " << c;
      EXPECT_NEAR(ink_ratio, 1, 0.05) << int(seeding) << " c " << c;
      // No seam: a break has one of the next line's within one spacing about as often as
      // independent uniform positions give (c / (1 - c) breaks x 2 x 2 mm / ~100 mm: 1 % at
      // c 0.2, 4 % at 0.5), not the ~100 % of aligned breaks; at c 0.5 (one break a line)
      // the places of neighbours' breaks along their lines are uncorrelated too.
      EXPECT_GE(tested, 10u);
      EXPECT_LE(aligned_share, 0.10) << int(seeding) << " c " << c;
      if (c == 0.5) {
        EXPECT_GE(x.size(), 20u);
        EXPECT_LE(std::fabs(r_xy), 0.3) << int(seeding) << " c " << c;
      }
      EXPECT_EQ(points_outside_mask(s, r.marks), 0u);
    }
  }
}

// A choppiness gradient: the dashes get shorter where c grows (and none where it is 0).
TEST(Choppiness, FollowsTheFieldAcrossTheShape) {
  HatchingShape s = square_shape(100, 50, kSpacing, 0.5, 90);  // vertical marks
  s.choppiness = ScalarGrid(s.cols, s.rows, 0.0);
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) s.choppiness.at(c, r) = c < s.cols / 2 ? 0.0 : 0.75;
  const EngineResult r = run_shape(s);
  double left = 0, right = 0;
  double nl = 0, nr = 0;
  for (const Mark& m : r.marks) {
    if (m.points.front().x < 45) left += length_of(m), ++nl;
    if (m.points.front().x > 55) right += length_of(m), ++nr;
  }
  std::printf("left (c 0): %.0f marks, mean %.1f mm; right (c 0.75): %.0f, mean %.1f mm\n", nl,
              left / nl, nr, right / nr);
  EXPECT_GT(left / nl, 90);                                  // continuous
  EXPECT_NEAR(right / nr / (left / nl), 0.25, 0.25 * 0.15);  // (1 - c) of it
}

}  // namespace
}  // namespace burin::test
