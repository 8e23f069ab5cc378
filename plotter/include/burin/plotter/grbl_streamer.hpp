// GRBL 1.1 streaming (see docs/streaming.md):
//   connect: flush, soft reset (0x18), wait for the banner, read the RX buffer size from $I
//   ([OPT:...,blocks,rx], default 128);
//   character counting (default): keep unacknowledged bytes incl. newlines <= the RX budget
//   (RX size - 1, or rx_budget);
//   send-response (--protocol simple): one line at a time;
//   error:N stops (or is counted and skipped with on_error continue); ALARM:N stops; a banner
//   mid-job stops (all in flight lost); the status query '?' is polled at <= 5 Hz so a busy
//   device (long move, no ok for a while) is told from a dead link; lines outstanding while the
//   device reports it is not moving (Idle, or an empty planner at the same MPos) for stall_ms
//   mean bytes were lost on the link: stop; a status position farther than path_tolerance_mm
//   from the path of the lines the device holds means a line was corrupted (path_watch.hpp):
//   stop with the pen up; at the end, G4 P0 and Idle.
//   Pause: feed hold '!' / cycle start '~'. Abort: hold, wait for the stop, soft reset, pen up.
#pragma once
#include <string>
#include <vector>

#include "burin/plotter/port.hpp"
#include "burin/plotter/stream.hpp"

namespace burin::plotter {

enum class GrblProtocol { character_counting, send_response };
enum class ErrorPolicy { stop, skip };

struct GrblOptions {
  GrblProtocol protocol = GrblProtocol::character_counting;
  ErrorPolicy on_error = ErrorPolicy::stop;
  int rx_buffer = 128;      // bytes; replaced by $I's value when the device reports one
  int rx_budget = 0;        // bytes kept in flight at most; 0 = the RX size - 1 (docs/streaming.md)
  int stall_ms = 2000;      // lines outstanding, device not moving this long: bytes were lost, stop
  int planner_blocks = 15;  // GRBL's usable planner blocks; $I's value when reported
  int status_period_ms = 250;           // '?' poll period (4 Hz; GRBL recommends <= 5 Hz)
  double path_tolerance_mm = 0.5;       // status position this far off the held path: stop; 0 off
  int dead_link_ms = 3000;              // silence (despite polls) after which the link is dead
  int banner_timeout_ms = 5000;         // wait for "Grbl x.y" after the soft reset
  std::size_t first_line = 0;           // resume: first job line to send
  std::vector<std::string> preamble{};  // resume: modal state / pen up, sent before first_line
  std::string pen_up = "M5";            // sent after an abort (after the soft reset)
  bool unlock = false;                  // in alarm lock after the reset: send $X and go on
};

// Streams lines[first_line..] to a GRBL device. Never throws; the report says how it ended.
StreamReport stream_grbl(Port& port, const std::vector<machine::OutputLine>& lines,
                         const GrblOptions& options, const StreamHooks& hooks);

// For a bare line (the protocol reader, machine::MachineDialect::read_line): true for lines
// after whose `ok` every earlier line has been executed, because GRBL synchronises its planner
// before acknowledging them (G4 dwell, M0-M2, M30; comments are not read).
bool grbl_line_synchronises(const std::string& line);

// For a bare line: seconds of a G4 P<seconds> dwell in it (GRBL 1.1: P is seconds), 0 if none.
double grbl_dwell_seconds(const std::string& line);

// Parses "[OPT:VL,15,128]" -> blocks 15, rx 128; false if the line is not an OPT report.
bool parse_grbl_opt(const std::string& line, int* blocks, int* rx);

}  // namespace burin::plotter
