// The state replayed before a resumed job continues.
#include <gtest/gtest.h>

#include "burin/plotter/resume.hpp"

namespace bp = burin::plotter;

TEST(ResumePreamble, GrblRestoresPositionMotionModeAndFeed) {
  const std::vector<burin::machine::OutputLine> lines = {
      {"; burin", -1},  {"G21", -1},       {"G90", -1},      {"M5", -1},
      {"G4 P0.15", -1}, {"G0 X10 Y20", 0}, {"M3 S1000", 0},  {"G1 X11 F3000", 0},
      {"Y21", 0},       {"M5", -1},        {"G4 P0.15", -1}, {"G0 X30", 1}};
  // Resuming at line 11 ("G0 X30", which leaves Y at 21 and relies on that).
  const auto p = bp::grbl_resume_preamble(lines, 11, "M5", "G4 P0.15");
  const std::vector<std::string> expected = {"G21",      "G90",        "M5",
                                             "G4 P0.15", "G0 X11 Y21", "G1 F3000"};
  EXPECT_EQ(p, expected);
  // Before any move: only the units, mode and pen.
  const auto q = bp::grbl_resume_preamble(lines, 3, "G0 Z5", "");
  EXPECT_EQ(q, (std::vector<std::string>{"G21", "G90", "G0 Z5"}));
}

TEST(ResumePreamble, GrblRestoresRapidModeAfterTheFeed) {
  const std::vector<burin::machine::OutputLine> lines = {
      {"G1 X1 Y1 F2000", 0}, {"G0 X5", -1}, {"Y7", 1}};
  const auto p = bp::grbl_resume_preamble(lines, 2, "M5", "");
  EXPECT_EQ(p, (std::vector<std::string>{"G21", "G90", "M5", "G0 X5 Y1", "G1 F2000", "G0"}));
}

TEST(ResumePreamble, CommentsDoNotCount) {
  const std::vector<burin::machine::OutputLine> lines = {{"G1 X1 Y2 F100 ; X99", 0},
                                                         {"(Y77) G0", 0}};
  const auto p = bp::grbl_resume_preamble(lines, 2, "M5", "");
  EXPECT_EQ(p, (std::vector<std::string>{"G21", "G90", "M5", "G0 X1 Y2", "G1 F100", "G0"}));
}

TEST(ResumePreamble, HpglReselectsPenAndVelocity) {
  const std::vector<burin::machine::OutputLine> lines = {
      {"IN;", -1},     {"SP1;", -1}, {"VS38;", -1}, {"PU0,0;", 0},
      {"PD40,40;", 0}, {"PU;", -1},  {"SP2;", -1},  {"PU80,0;", 1}};
  EXPECT_EQ(bp::hpgl_resume_preamble(lines, 7),
            (std::vector<std::string>{"IN;", "SP2;", "VS38;", "PU;"}));
  EXPECT_EQ(bp::hpgl_resume_preamble(lines, 0), (std::vector<std::string>{"IN;", "PU;"}));
}
