// SVG geometry through the importer: path commands, transforms, basic shapes, flattening error.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_svg_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

using test::barrier_curves;
using test::max_deviation;

constexpr double kTol = 0.05;

void expect_points(const Polyline& got, const Polyline& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x, want[i].x, 1e-4) << "point " << i;
    EXPECT_NEAR(got[i].y, want[i].y, 1e-4) << "point " << i;
  }
}

TEST(SvgPath, LinesAbsoluteAndRelativeAgree) {
  const Polyline want{{10, 10}, {20, 10}, {20, 30}, {5, 30}, {5, 35}};
  expect_points(barrier_curves("M 10,10 L 20,10 V 30 H 5 L 5 35")[0], want);
  expect_points(barrier_curves("m 10,10 l 10,0 v 20 h -15 l 0 5")[0], want);
  expect_points(barrier_curves("m 10,10 10,0 0,20 -15,0 0,5")[0], want);  // implicit l after m
}

TEST(SvgPath, NumberSyntaxWithoutSeparators) {
  expect_points(barrier_curves("M1.5.5L-2e1-3")[0], {{1.5, 0.5}, {-20, -3}});
  expect_points(barrier_curves("M+1,2e+1l.5-.5")[0], {{1, 20}, {1.5, 19.5}});
}

TEST(SvgPath, SeveralSubpathsAndClose) {
  const auto c = barrier_curves("M 0 0 L 10 0 L 10 10 Z L 0 20 M 50 50 L 60 60");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].back(), (Vec2{10, 10}));  // the closing edge is implicit
  EXPECT_EQ(c[1].front(), (Vec2{0, 0}));   // after Z the pen is back at the start
  EXPECT_EQ(c[1].back(), (Vec2{0, 20}));
  EXPECT_EQ(c[2].front(), (Vec2{50, 50}));
}

TEST(SvgPath, CubicIsFlattenedWithinTolerance) {
  const Vec2 p0{10, 80}, p1{20, 10}, p2{80, 10}, p3{90, 80};
  const Polyline line = barrier_curves("M 10 80 C 20 10 80 10 90 80")[0];
  std::vector<Vec2> truth;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i / 2000.0, u = 1 - t;
    truth.push_back(p0 * (u * u * u) + p1 * (3 * u * u * t) + p2 * (3 * u * t * t) +
                    p3 * (t * t * t));
  }
  EXPECT_LE(max_deviation(truth, line), kTol);
  // Not absurdly fine either: a coarser tolerance needs fewer points.
  EXPECT_LT(barrier_curves("M 10 80 C 20 10 80 10 90 80", 1.0)[0].size(), line.size());
  EXPECT_LE(max_deviation(truth, barrier_curves("M 10 80 C 20 10 80 10 90 80", 1.0)[0]), 1.0);
}

TEST(SvgPath, SmoothCurvesReflectTheLastControlPoint) {
  // S after C reflects c2 about the current point: equals the explicit C.
  const auto smooth = barrier_curves("M 0 50 C 10 30 20 30 30 50 S 50 70 60 50")[0];
  const auto explicit_c = barrier_curves("M 0 50 C 10 30 20 30 30 50 C 40 70 50 70 60 50")[0];
  expect_points(smooth, explicit_c);
  const auto t = barrier_curves("M 0 50 Q 15 20 30 50 T 60 50")[0];
  const auto q = barrier_curves("M 0 50 Q 15 20 30 50 Q 45 80 60 50")[0];
  expect_points(t, q);
  const auto rel = barrier_curves("m 0 50 q 15 -30 30 0 t 30 0")[0];
  expect_points(rel, q);
}

TEST(SvgPath, ArcsLieOnTheirCircleWithinTolerance) {
  // Inkscape's circle as a path: four relative arcs with implicit repetition.
  const auto c = barrier_curves(
      "m 80,50 a 30,30 0 0 1 -30,30 30,30 0 0 1 -30,-30 30,30 0 0 1 30,-30 30,30 0 0 1 30,30 z")[0];
  ASSERT_GT(c.size(), 40u);
  for (Vec2 p : c) EXPECT_NEAR(distance(p, {50, 50}), 30, 1e-4);
  double worst = 0;
  for (std::size_t i = 1; i < c.size(); ++i)
    worst = std::max(worst, 30 - distance((c[i - 1] + c[i]) * 0.5, {50, 50}));
  EXPECT_LE(worst, kTol);
  EXPECT_GT(worst, kTol / 4);  // the tolerance is used, not wasted
}

TEST(SvgPath, ArcFlagsSweepAndLargeArcChooseTheRightCentre) {
  // From (40,50) to (60,50) with r = 10: a half circle; sweep 1 goes through y < 50 (up on the
  // page is negative y, and positive-angle direction in SVG is clockwise on screen).
  const auto up = barrier_curves("M 40 50 A 10 10 0 0 1 60 50")[0];
  const auto down = barrier_curves("M 40 50 A 10 10 0 0 0 60 50")[0];
  EXPECT_NEAR(up[up.size() / 2].y, 40, 0.1);
  EXPECT_NEAR(down[down.size() / 2].y, 60, 0.1);
  // Radii too small are scaled up (SVG F.6.6): still a half circle of radius 10.
  const auto scaled = barrier_curves("M 40 50 A 1 1 0 0 1 60 50");
  for (Vec2 p : scaled[0]) EXPECT_NEAR(distance(p, {50, 50}), 10, 1e-4);
  // Flags written without separators.
  EXPECT_NEAR(barrier_curves("M40,50a10,10 0 0120,0")[0].back().x, 60, 1e-9);
  EXPECT_NEAR(barrier_curves("M40,50a10,10 0 01 20,0")[0].back().x, 60, 1e-9);
  // Large arc of an ellipse rotated 30 degrees: endpoints exact.
  const auto big = barrier_curves("M 30 50 A 20 10 30 1 0 50 40")[0];
  EXPECT_NEAR(big.back().x, 50, 1e-9);
  EXPECT_NEAR(big.back().y, 40, 1e-9);
}

TEST(SvgPath, TransformsOnGroupsAndElementsCompose) {
  const double r = std::numbers::pi / 6;
  // rotate(30) then translate: SVG lists apply right to left.
  const auto c =
      barrier_curves("M 10 0 L 20 0", kTol, R"~(transform="translate(5,7) rotate(30)")~")[0];
  EXPECT_NEAR(c[0].x, 5 + 10 * std::cos(r), 1e-4);
  EXPECT_NEAR(c[0].y, 7 + 10 * std::sin(r), 1e-4);
  const auto m =
      barrier_curves("M 1 2 L 3 4", kTol, R"~(transform="matrix(2,0.5,-1,3,10,20)")~")[0];
  EXPECT_NEAR(m[0].x, 2 * 1 - 1 * 2 + 10, 1e-4);
  EXPECT_NEAR(m[0].y, 0.5 * 1 + 3 * 2 + 20, 1e-4);
  const auto s =
      barrier_curves("M 10 10 L 20 10", kTol, R"~(transform="scale(2 3) skewX(45)")~")[0];
  EXPECT_NEAR(s[0].x, 2 * (10 + 10), 1e-4);
  EXPECT_NEAR(s[0].y, 30, 1e-4);
  const auto ry =
      barrier_curves("M 10 0 L 10 10", kTol, R"~(transform="skewY(45) rotate(90, 10, 0)")~")[0];
  EXPECT_NEAR(ry[1].x, 0, 1e-4);  // (10,10) rotated about (10,0) by 90 -> (0, 0); skewY: y += x
  EXPECT_NEAR(ry[1].y, 0, 1e-4);
}

TEST(SvgPath, BasicShapes) {
  const nlohmann::json scene =
      svg_to_scene_json(test::drawing(R"(<circle id="barrier-c" cx="50" cy="50" r="20"/>
                      <line id="barrier-l" x1="1" y1="2" x2="3" y2="4"/>
                      <polyline id="barrier-p" points="0,0 10,0 10,10"/>
                      <polygon id="barrier-g" points="20 20 30 20 30 30"/>
                      <rect id="barrier-r" x="10" y="60" width="30" height="20" rx="5"/>
                      <ellipse id="barrier-e" cx="50" cy="50" rx="20" ry="10"/>)"),
                        "t.svg");
  const auto c = test::curves(scene["shapes"][0]["barriers"]);
  ASSERT_EQ(c.size(), 6u);
  for (Vec2 p : c[0]) EXPECT_NEAR(distance(p, {50, 50}), 20, 1e-4);
  EXPECT_EQ(c[1], (Polyline{{1, 2}, {3, 4}}));
  EXPECT_EQ(c[2].size(), 3u);
  EXPECT_EQ(c[3].size(), 3u);  // closing is implicit
  for (Vec2 p : c[4]) {        // rounded rect: inside its box, corners cut
    EXPECT_GE(p.x, 10 - 1e-9);
    EXPECT_LE(p.x, 40 + 1e-9);
    EXPECT_GT(distance(p, {10, 60}), 1.0);
  }
  for (Vec2 p : c[5])
    EXPECT_NEAR(std::pow((p.x - 50) / 20, 2) + std::pow((p.y - 50) / 10, 2), 1, 1e-4);
}

TEST(SvgPath, MalformedDataNamesTheElement) {
  const std::string msg =
      test::import_error(test::drawing(R"(<path id="barrier7" d="M 0 0 L 5"/>)"));
  EXPECT_EQ(msg.rfind("drawing.svg: element \"barrier7\": expected a number", 0), 0u) << msg;
  EXPECT_NE(test::import_error(test::drawing(R"(<path id="barrier7" d="M 0 0 X 5 5"/>)"))
                .find("unknown path command 'X'"),
            std::string::npos);
  EXPECT_NE(test::import_error(test::drawing(R"(<path id="barrier7" d="L 5 5"/>)"))
                .find("element \"barrier7\""),
            std::string::npos);
  EXPECT_NE(test::import_error(test::drawing(R"(<path id="barrier7" d="M0 0 A 1 1 0 2 1 5 5"/>)"))
                .find("arc flag"),
            std::string::npos);
  EXPECT_NE(test::import_error(
                test::drawing(R"~(<path id="barrier7" transform="rotate(1,2)" d="M0 0 L1 1"/>)~"))
                .find("rotate() takes 1 or 3 numbers"),
            std::string::npos);
  EXPECT_NE(test::import_error(test::drawing(R"(<circle id="barrier7" r="-1"/>)"))
                .find("positive radius"),
            std::string::npos);
}

}  // namespace
}  // namespace burin
