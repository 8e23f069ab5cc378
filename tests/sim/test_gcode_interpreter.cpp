// G-code interpreter: GRBL's error numbers for every rejected block, modal state, pen rules.
#include <gtest/gtest.h>

#include <cmath>

#include "burin/sim/gcode_interpreter.hpp"

namespace burin::sim {
namespace {

MachineProfile servo_machine() {
  MachineProfile m;
  m.name = "test-servo";
  m.pen_lift = PenLift::servo;
  m.servo_up = 0;
  m.servo_down = 1000;
  return m;
}

GrblStatus run(GcodeInterpreter& g, const std::string& line, std::vector<Block>* out = nullptr) {
  std::vector<Block> blocks;
  const GrblStatus s = g.execute(line, 1, blocks);
  if (out) *out = blocks;
  return s;
}

struct ErrorCase {
  const char* setup;  // executed first, must be ok
  const char* line;
  GrblStatus expected;
};

class GrblErrorPaths : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(GrblErrorPaths, AnswersGrblsOwnCode) {
  const MachineProfile m = servo_machine();
  GcodeInterpreter g(m);
  if (*GetParam().setup) {
    ASSERT_EQ(run(g, GetParam().setup), GrblStatus::ok);
  }
  const Vec3 before = g.position();
  std::vector<Block> blocks;
  EXPECT_EQ(run(g, GetParam().line, &blocks), GetParam().expected) << GetParam().line;
  EXPECT_TRUE(blocks.empty()) << "a rejected block must not move";
  EXPECT_EQ(g.position().x, before.x);
}

INSTANTIATE_TEST_SUITE_P(
    EveryCode, GrblErrorPaths,
    ::testing::Values(
        ErrorCase{"", "123", GrblStatus::expected_command_letter},
        ErrorCase{"", "G1 X", GrblStatus::bad_number_format},
        ErrorCase{"", "G1 X1.2.3 F100", GrblStatus::expected_command_letter},
        ErrorCase{"", "G1 X-- F100", GrblStatus::bad_number_format},
        ErrorCase{"", "G1 X1 F-5", GrblStatus::negative_value},
        ErrorCase{"", "G0 X1 Y1 Z1 F1000 S100 (a long comment does not count) X",
                  GrblStatus::bad_number_format},
        ErrorCase{
            "",
            "G1X100.000Y100.000Z100.000F1000.000S1000G1X100.000Y100.000Z100.000F1000.000S1000N1",
            GrblStatus::overflow},
        ErrorCase{"", "G18", GrblStatus::unsupported_command},
        ErrorCase{"", "G54", GrblStatus::unsupported_command},
        ErrorCase{"", "G1.5 X1", GrblStatus::unsupported_command},
        ErrorCase{"", "M8", GrblStatus::unsupported_command},
        ErrorCase{"", "T1", GrblStatus::unsupported_command},
        ErrorCase{"", "G0 Q1", GrblStatus::unsupported_command},
        ErrorCase{"", "G0 G1 X1", GrblStatus::modal_group_violation},
        ErrorCase{"", "G20 G21", GrblStatus::modal_group_violation},
        ErrorCase{"", "M3 M5", GrblStatus::modal_group_violation},
        ErrorCase{"", "G1 X10", GrblStatus::undefined_feed_rate},
        ErrorCase{"", "G0 G28 X1", GrblStatus::axis_command_conflict},
        ErrorCase{"", "G0 X1 X2", GrblStatus::word_repeated},
        ErrorCase{"", "G92", GrblStatus::no_axis_words},
        ErrorCase{"", "N99999999 G0 X1", GrblStatus::invalid_line_number},
        ErrorCase{"", "G4", GrblStatus::value_word_missing},
        ErrorCase{"G1 F100", "G2 Z1 I1", GrblStatus::no_axis_words_in_plane},
        ErrorCase{"G1 F100", "G2 X0 Y0 R5", GrblStatus::invalid_target},
        ErrorCase{"G1 F100", "G2 X30 Y0 R5", GrblStatus::arc_radius_error},
        ErrorCase{"G1 F100", "G2 X10 Y10 I3 J0", GrblStatus::invalid_target},
        ErrorCase{"G1 F100", "G2 X10 Y10", GrblStatus::no_offsets_in_plane},
        ErrorCase{"", "G0 X1 P5", GrblStatus::unused_words},
        ErrorCase{"", "G1 X1 I2 F100", GrblStatus::unused_words}));

TEST(GcodeInterpreter, CommentsSpacesAndCaseAreIgnoredLikeGrbl) {
  const MachineProfile m = servo_machine();
  GcodeInterpreter g(m);
  std::vector<Block> b;
  ASSERT_EQ(run(g, "g1 x 10 (move y5) f600 ; y7 trailing", &b), GrblStatus::ok);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_DOUBLE_EQ(b[0].to.x, 10);
  EXPECT_DOUBLE_EQ(b[0].to.y, 0);  // y5 and y7 were comments
  EXPECT_DOUBLE_EQ(g.feed(), 600);
  EXPECT_EQ(run(g, ""), GrblStatus::ok);
  EXPECT_EQ(run(g, "(only a comment)"), GrblStatus::ok);
}

TEST(GcodeInterpreter, ModalMotionDistanceUnitsAndOffsets) {
  const MachineProfile m = servo_machine();
  GcodeInterpreter g(m);
  std::vector<Block> b;
  ASSERT_EQ(run(g, "G1 X10 Y10 F1000"), GrblStatus::ok);
  ASSERT_EQ(run(g, "X20", &b), GrblStatus::ok);  // G1 stays modal
  ASSERT_EQ(b.size(), 1u);
  EXPECT_FALSE(b[0].rapid);
  ASSERT_EQ(run(g, "G91 X5 Y-2"), GrblStatus::ok);
  EXPECT_DOUBLE_EQ(g.position().x, 25);
  EXPECT_DOUBLE_EQ(g.position().y, 8);
  ASSERT_EQ(run(g, "G90 G20 X1"), GrblStatus::ok);
  EXPECT_NEAR(g.position().x, 25.4, 1e-9);
  ASSERT_EQ(run(g, "G21 G92 X0 Y0"), GrblStatus::ok);  // here is now work zero
  ASSERT_EQ(run(g, "G0 X10"), GrblStatus::ok);
  EXPECT_NEAR(g.position().x, 35.4, 1e-9);  // machine position
  ASSERT_EQ(run(g, "G28"), GrblStatus::ok);
  EXPECT_DOUBLE_EQ(g.position().x, 0);
  EXPECT_DOUBLE_EQ(g.position().y, 0);
}

TEST(GcodeInterpreter, ArcsEndOnTargetAndStayOnTheCircle) {
  const MachineProfile m = servo_machine();
  GcodeInterpreter g(m);
  ASSERT_EQ(run(g, "G0 X20 Y10"), GrblStatus::ok);
  std::vector<Block> b;
  ASSERT_EQ(run(g, "G3 X0 Y10 I-10 J0 F500", &b), GrblStatus::ok);  // half circle round (10,10)
  ASSERT_GT(b.size(), 20u);
  for (const Block& s : b) EXPECT_NEAR(std::hypot(s.to.x - 10, s.to.y - 10), 10, 1e-9);
  EXPECT_DOUBLE_EQ(b.back().to.x, 0);
  EXPECT_DOUBLE_EQ(b.back().to.y, 10);
  // Counter-clockwise from (20,10) to (0,10) passes y = 20 (positive angles).
  double max_y = 0;
  for (const Block& s : b) max_y = std::max(max_y, s.to.y);
  EXPECT_NEAR(max_y, 20, 0.01);
  ASSERT_EQ(run(g, "G2 X20 Y10 R10", &b), GrblStatus::ok);
  EXPECT_NEAR(g.position().x, 20, 1e-9);
}

TEST(GcodeInterpreter, ServoPenIsDownAtOrAboveTheMidpointS) {
  const MachineProfile m = servo_machine();  // up 0, down 1000: threshold 500
  GcodeInterpreter g(m);
  std::vector<Block> b;
  ASSERT_EQ(run(g, "M3 S499"), GrblStatus::ok);
  ASSERT_EQ(run(g, "G1 X1 F100", &b), GrblStatus::ok);
  EXPECT_FALSE(b[0].pen_down);
  ASSERT_EQ(run(g, "S500"), GrblStatus::ok);
  ASSERT_EQ(run(g, "G1 X2", &b), GrblStatus::ok);
  EXPECT_TRUE(b[0].pen_down);
  ASSERT_EQ(run(g, "M5"), GrblStatus::ok);
  ASSERT_EQ(run(g, "G1 X3", &b), GrblStatus::ok);
  EXPECT_FALSE(b[0].pen_down) << "M5 is pen up whatever S says";
}

TEST(GcodeInterpreter, ZAxisPenIsDownAtOrBelowTheMidpointZ) {
  MachineProfile m = servo_machine();
  m.pen_lift = PenLift::z_axis;
  m.z_up = 5;
  m.z_down = 0;  // threshold 2.5
  GcodeInterpreter g(m);
  std::vector<Block> b;
  ASSERT_EQ(run(g, "G0 Z5"), GrblStatus::ok);
  ASSERT_EQ(run(g, "G1 X10 F100", &b), GrblStatus::ok);
  EXPECT_FALSE(b[0].pen_down);
  ASSERT_EQ(run(g, "G1 Z2.5"), GrblStatus::ok);
  ASSERT_EQ(run(g, "G1 X20", &b), GrblStatus::ok);
  EXPECT_TRUE(b[0].pen_down);
  ASSERT_EQ(run(g, "G1 Z2.6"), GrblStatus::ok);
  ASSERT_EQ(run(g, "G1 X30", &b), GrblStatus::ok);
  EXPECT_FALSE(b[0].pen_down);
}

TEST(GcodeInterpreter, DwellAndParserState) {
  const MachineProfile m = servo_machine();
  GcodeInterpreter g(m);
  std::vector<Block> b;
  ASSERT_EQ(run(g, "G4 P0.25", &b), GrblStatus::ok);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].kind, Block::Kind::dwell);
  EXPECT_DOUBLE_EQ(b[0].seconds, 0.25);
  ASSERT_EQ(run(g, "G1 G91 M3 S750 F1200"), GrblStatus::ok);
  EXPECT_EQ(g.parser_state(), "[GC:G1 G54 G17 G21 G91 G94 M3 M9 T0 F1200 S750]");
}

}  // namespace
}  // namespace burin::sim
