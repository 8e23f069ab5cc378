// One line of a job as the writer hands it over: its text, the mark it draws and what it does.
// Later stages (streamer, journal, resume, the simulator's operator) use the meaning and never
// read the text back. The lines of one mark (travel into it, pen down, drawing, lifts between
// its own pieces) are contiguous, so a streamer can journal acknowledged marks and resume
// after one.
#pragma once
#include <string>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/machine/dialect.hpp"

namespace burin::machine {

enum class PenAction : unsigned char {
  none,    // the pen stays as it is
  up,      // lifts the pen
  down,    // puts the pen on the paper
  select,  // takes pen `pen` (HP-GL SPn; SP0 = none, which also lifts)
};

enum class Motion : unsigned char {
  none,    // the line sets no motion mode
  rapid,   // G0 / HP-GL pen-up travel: at the machine's rapid or travel rate
  linear,  // G1 / HP-GL pen-down: at the feed rate
};

// What a line does, as its writer knows it. Positions are machine units (G-code: mm; HP-GL:
// plotter units), in the order the line commands them.
struct LineMeaning {
  bool known = false;            // false: bare text from outside a writer (see with_meaning())
  std::vector<Vec2> moves;       // XY targets of the line's moves, in order
  Motion motion = Motion::none;  // the mode its moves use (G-code: also a bare G0 / G1)
  bool has_z = false;            // G-code: the line moves Z to `z` (a Z-axis pen lift or drop)
  double z = 0;                  // machine mm, when has_z
  double feed = 0;               // > 0: the feed rate (mm/min) the line sets for later moves
  PenAction pen_action = PenAction::none;
  int pen = 0;                // the pen in the holder while the line runs (after a select)
  bool synchronises = false;  // the device executes everything before it before acknowledging
  double dwell_seconds = 0;   // the line waits this long with nothing moving
  bool pause = false;         // the program stops until the operator resumes (M0: pen change)
  // G-code read from text: the line moves or redefines coordinates in a way the reader does not
  // follow (an arc, homing, probing, machine or offset coordinates, a jog), so no position after
  // it is known. The writers never emit such a line.
  bool path_lost = false;
  // False while a target's X or Y is not known: bare G-code before its first absolute X and Y,
  // or a relative move from there. The writers' lines always know theirs.
  bool target_known = true;
};

struct OutputLine {
  std::string text;  // without the line terminator
  int mark = -1;     // the mark it draws, -1 for setup, pen changes, travel between marks, end
  LineMeaning meaning{};
};

struct MachineProfile;

// The meaning of every line that has none (bare text: a job file, a hand-made line), read
// once by the dialect's protocol reader (MachineDialect::read_line), state carried from line
// to line. Lines that carry their meaning are kept as they are.
std::vector<OutputLine> with_meaning(std::vector<OutputLine> lines, const MachineProfile& m);
// One line's meaning: its own if it carries one, else read from its text; either way the
// reader's state moves on past the line.
LineMeaning meaning_of(const OutputLine& line, const MachineProfile& m, ReadState& state);

// The pens the operator puts in where the protocol leaves pens to the person at the machine:
// the pen of the first line that puts a pen down, then the pen of every program pause after it.
std::vector<int> operator_pens(const std::vector<OutputLine>& lines);

// Writes the lines, each followed by '\n', atomically (burin::write_file_atomically).
void save_lines(const std::string& path, const std::vector<OutputLine>& lines);
// Total bytes of the lines including one '\n' each.
std::size_t byte_count(const std::vector<OutputLine>& lines);

}  // namespace burin::machine
