// The writers hand every line over with its meaning. What they say a line does must be what
// the protocol says it does: each line's text, read by the dialect's one protocol reader
// (machine::MachineDialect::read_line), means the same moves, motion, feed, pen action,
// synchronisation, dwell and pause. For every shipped profile, two pens.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "burin/gcode/dialect_writer.hpp"
#include "burin/machine/output_line.hpp"
#include "plan_fixtures.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

using machine::LineMeaning;
using machine::PenAction;

MachineProfile shipped(const std::string& name) {
  return load_machine_profile(std::string(BURIN_SOURCE_DIR) + "/configs/machines/" + name +
                              ".toml");
}

std::vector<OutputLine> two_pen_job(const MachineProfile& m) {
  const std::vector<Mark> marks = test::hatching_marks(6, 8, 30, 30, 120, 90, true);
  return write_job(test::plan_on(marks, m, m.default_paper), m);
}

class LineMeaningOf : public ::testing::TestWithParam<const char*> {};

TEST_P(LineMeaningOf, EveryWrittenLineMeansWhatItsTextSays) {
  const MachineProfile m = shipped(GetParam());
  const std::vector<OutputLine> lines = two_pen_job(m);
  ASSERT_GT(lines.size(), 100u);
  machine::ReadState state;
  std::size_t moves = 0, lifts = 0, drops = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const LineMeaning& said = lines[i].meaning;
    const LineMeaning read = m.dialect_part().read_line(lines[i].text, m, state);
    const std::string where = "line " + std::to_string(i + 1) + " \"" + lines[i].text + "\"";
    ASSERT_TRUE(said.known) << where;
    ASSERT_EQ(said.moves.size(), read.moves.size()) << where;
    for (std::size_t k = 0; k < said.moves.size(); ++k) {
      EXPECT_EQ(said.moves[k].x, read.moves[k].x) << where;
      EXPECT_EQ(said.moves[k].y, read.moves[k].y) << where;
    }
    EXPECT_EQ(said.motion, read.motion) << where;
    EXPECT_EQ(said.feed, read.feed) << where;
    EXPECT_EQ(said.has_z, read.has_z) << where;
    if (said.has_z) {
      EXPECT_EQ(said.z, read.z) << where;
    }
    EXPECT_EQ(said.pen_action, read.pen_action) << where;
    EXPECT_EQ(said.synchronises, read.synchronises) << where;
    EXPECT_EQ(said.dwell_seconds, read.dwell_seconds) << where;
    EXPECT_EQ(said.pause, read.pause) << where;
    moves += said.moves.size();
    lifts += said.pen_action == PenAction::up;
    drops += said.pen_action == PenAction::down;
  }
  EXPECT_GT(moves, 200u);
  EXPECT_GT(lifts, 10u);
  EXPECT_GT(drops, 10u);
}

TEST_P(LineMeaningOf, PenNumbersFollowThePlanAndTheOperatorGetsThemInOrder) {
  const MachineProfile m = shipped(GetParam());
  const std::vector<OutputLine> lines = two_pen_job(m);
  // Every line that draws runs with the pen of the mark it draws.
  const std::vector<Mark> marks = test::hatching_marks(6, 8, 30, 30, 120, 90, true);
  std::size_t drawing = 0;
  for (const OutputLine& l : lines)
    if (l.mark >= 0 && l.meaning.pen_action == PenAction::down) {
      EXPECT_EQ(l.meaning.pen, marks[std::size_t(l.mark)].pen) << l.text;
      ++drawing;
    }
  EXPECT_GT(drawing, 10u);
  // The pens the operator must put in: pen 1 first; GRBL then pen 2 at the M0 (HP-GL selects
  // its pens itself, SPn, and has no pause).
  const std::vector<int> pens = machine::operator_pens(lines);
  ASSERT_FALSE(pens.empty());
  EXPECT_EQ(pens.front(), 1);
  if (m.dialect == Dialect::grbl) {
    EXPECT_EQ(pens, (std::vector<int>{1, 2}));
  }
  // HP-GL: the protocol reader learns the pens from SPn just as the writer set them.
  if (m.dialect == Dialect::hpgl) {
    const std::vector<OutputLine> bare = [&] {
      std::vector<OutputLine> out;
      for (const OutputLine& l : lines) out.push_back({l.text, l.mark});
      return out;
    }();
    const std::vector<OutputLine> read = machine::with_meaning(bare, m);
    for (std::size_t i = 0; i < lines.size(); ++i)
      EXPECT_EQ(read[i].meaning.pen, lines[i].meaning.pen) << lines[i].text;
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, LineMeaningOf,
                         ::testing::Values("generic-grbl-servo", "grbl-z-axis", "hp7475a",
                                           "roland-dxy1300", "axidraw-v3"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace burin::gcode
