// PathWatch: the path a G-code job commands, line by line, as the GRBL streamer checks status
// positions against it. Bare lines get their meaning from the one GRBL reader, as the streamer
// gives them; lines a writer made carry their own.
#include "burin/plotter/path_watch.hpp"

#include <gtest/gtest.h>

#include "burin/machine/dialect.hpp"
#include "burin/machine/profile.hpp"

namespace {

using burin::Vec2;
using burin::plotter::PathWatch;
namespace bm = burin::machine;

PathWatch watch(std::initializer_list<const char*> lines) {
  const bm::MachineProfile profile;
  bm::ReadState state;
  PathWatch w;
  for (const char* l : lines)
    w.add(bm::machine_dialect(bm::Dialect::grbl).read_line(l, profile, state));
  return w;
}

TEST(PathWatch, FollowsModalMovesAsTheWritersEmitThem) {
  // 0 G21, 1 G90, 2 first move (start unknown), 3 pen down, 4 modal X Y, 5 only X changes.
  const PathWatch w =
      watch({"G21", "G90", "G1 X10 Y10 F6000", "M3 S1000", "X50 Y10 F3000", "X50 Y40"});
  EXPECT_LT(w.distance({0, 0}, 2, 2), 0);  // the first move starts where the device was
  EXPECT_NEAR(w.distance({30, 10}, 4, 4), 0, 1e-12);
  EXPECT_NEAR(w.distance({30, 13}, 4, 4), 3, 1e-12);
  EXPECT_NEAR(w.distance({50, 25}, 3, 5), 0, 1e-12);
  EXPECT_NEAR(w.distance({53, 25}, 3, 5), 3, 1e-12);
  EXPECT_NEAR(w.distance({10, 10}, 3, 3), 0, 1e-12);  // M3 holds the pen where it is
  EXPECT_FALSE(w.moves(3));
  EXPECT_TRUE(w.moves(4));
}

TEST(PathWatch, AStrayPointIsFarFromEveryHeldSegment) {
  // "X62.039" with its first digit lost would go to X2.039; the intended path does not.
  const PathWatch w = watch({"G90", "G1 X0 Y0", "X62.039 Y20", "X70 Y25"});
  EXPECT_GT(w.distance({20, 18}, 2, 3), 10);
  EXPECT_NEAR(w.distance({62.039, 20}, 2, 3), 0, 1e-9);
}

TEST(PathWatch, RelativeAndInchMovesAreFollowed) {
  const PathWatch w = watch({"G90 G0 X10 Y10", "G91", "G1 X5", "G20 Y1", "G90 G21"});
  EXPECT_NEAR(w.distance({15, 10}, 2, 2), 0, 1e-12);
  EXPECT_NEAR(w.distance({15, 35.4}, 3, 3), 0, 1e-9);
  EXPECT_NEAR(w.distance({15, 22}, 3, 3), 0, 1e-9);
}

TEST(PathWatch, WhatItDoesNotFollowMakesThePathUnknownNeverWrong) {
  for (const char* line : {"G2 X20 Y10 I5 J0", "G92 X0 Y0", "G28", "G53 G0 X0", "$J=X5 F100"}) {
    const PathWatch w = watch({"G90 G1 X10 Y10", "X20 Y10", line, "X30 Y30"});
    EXPECT_GE(w.distance({15, 10}, 1, 1), 0) << line;
    EXPECT_LT(w.distance({15, 10}, 1, 2), 0) << line;
    EXPECT_LT(w.distance({25, 20}, 3, 3), 0) << line;
  }
  // Comments and a lone letter move nothing.
  const PathWatch c = watch({"G90 G1 X10 Y10", "(X99 Y99) ; X77", "X", "X20"});
  EXPECT_NEAR(c.distance({10, 10}, 1, 2), 0, 1e-12);
  EXPECT_NEAR(c.distance({15, 10}, 3, 3), 0, 1e-12);
}

// The watch reads meanings, never text: a writer's line is followed by what the writer said it
// does, whatever its text holds.
TEST(PathWatch, FollowsTheWritersMeaningNotTheText) {
  PathWatch w;
  for (Vec2 p : {Vec2{10, 10}, Vec2{50, 10}}) {
    bm::LineMeaning m;
    m.known = true;
    m.motion = bm::Motion::linear;
    m.moves = {p};
    w.add(m);
  }
  EXPECT_NEAR(w.distance({30, 10}, 1, 1), 0, 1e-12);
  EXPECT_NEAR(w.distance({30, 14}, 1, 1), 4, 1e-12);
  bm::LineMeaning lost;
  lost.known = lost.path_lost = true;
  w.add(lost);
  EXPECT_LT(w.distance({30, 10}, 1, 2), 0);
}

}  // namespace
