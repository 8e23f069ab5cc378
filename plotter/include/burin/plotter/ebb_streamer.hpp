// Streaming to EiBotBoard plotters (AxiDraw, NextDraw, EggBot; docs/ebb.md). The EBB has no
// line numbers and no character counting: it answers a motion command once the command is in
// its motion FIFO, and stops reading the port while the FIFO is full. So flow is the port's
// own back-pressure, with no more commands unanswered than the board can hold (its FIFO, the
// move running, one in its parser). On firmware >= 3.0 the session switches to the future
// reply syntax (CU,10,1), turns on command checksums (CU,54,1), deepens the FIFO (QU,2, CU,4)
// and arms the power-loss flag (CU,60). QG polls, bounded, watch the PRG button (bit 5: pause
// with the pen up) and the power (bit 6: stop, pen up). A board that answers in the legacy
// syntax mid-session has rebooted (stop, pen up, motors off); a line with another pen than
// the one before waits for the pen change. Every wait has a bound (docs/ebb.md, "Streamer").
#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "burin/machine/profile.hpp"
#include "burin/plotter/port.hpp"
#include "burin/plotter/stream.hpp"

namespace burin::plotter {

struct EbbOptions {
  int fifo_depth = 16;          // CU,4 request (firmware >= 3.0), capped by QU,2
  int reply_timeout_ms = 3000;  // V, CU, QG, QS ... must be answered within this
  int stall_ms = 30000;       // a motion command unanswered this long (the FIFO never drains): stop
  int poll_ms = 200;          // QG / QU,6 period while streaming
  int power_threshold = 250;  // CU,60 (0.0295 V units: 7.4 V); 0 = no power-loss detection
  bool checksums = true;      // CU,54,1 on firmware >= 3.0
  std::size_t first_line = 0;           // resume: first job line to send
  std::vector<std::string> preamble{};  // resume: lines sent before it (pen up, travel, pen)
  // Resume from where the board is: called once connected with its QS; returns the preamble
  // and may move first_line on (*first). Replaces `preamble` when set.
  std::function<std::vector<std::string>(const long long board[2], std::size_t* first)>
      resume_from{};
  std::string pen_up = "SP,1,150";  // sent when a session stops early
  // The motor step position after each job line (the writer knows it); lets a stop mid-job
  // name the last move the board completed from its QS. Empty: counted conservatively.
  std::vector<std::array<long long, 2>> line_end_steps{};
};

// What the session learnt of the board.
struct EbbBoardState {
  std::string firmware;  // "3.0.2"
  int fifo_depth = 1;
  bool steps_known = false;
  long long steps[2] = {0, 0};  // QS at the end of the session
};

StreamReport stream_ebb(Port& port, const std::vector<machine::OutputLine>& lines,
                        const EbbOptions& options, const StreamHooks& hooks,
                        EbbBoardState* board = nullptr);

// Asks the board its firmware version (V, bounded by timeout_ms) after ending any half command
// an earlier session left: "3.0.2". Not ok: *message says why; PortStatus::timeout also when
// the board answers something that is not a version (not an EBB). *legacy (if given): it
// answered in the legacy syntax (not "V,...").
PortStatus ebb_firmware_version(Port& port, int timeout_ms, std::string* version,
                                std::string* message, bool* legacy = nullptr);

// What a resumed session sends before job line `first` when the board stands at `board` (its
// QS), and the line it then continues with: the pen up, then either the rest of line `first`
// from inside it (the board stopped on it; pen down first if it draws), or a pen-up move to
// where that line starts (and the pen down if it draws). Moves as the planner's: LM
// trapezoids at the profile's limits, or one slow SM move where the profile has no LM.
struct EbbResumeLines {
  std::vector<std::string> lines;
  std::size_t first = 0;
};
EbbResumeLines ebb_resume_lines(const std::vector<machine::OutputLine>& job, std::size_t first,
                                const long long board[2], const machine::MachineProfile& m);

// "CMD,...,<checksum>": the firmware's 8-bit two's-complement sum of the bytes before it.
std::string with_ebb_checksum(const std::string& command);

}  // namespace burin::plotter
