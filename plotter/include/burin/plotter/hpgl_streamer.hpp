// HPGL streaming to pen plotters (HP 7475A style, see docs/streaming.md):
//   flow through the port (XON/XOFF or RTS/CTS: the driver stops our output when the device
//   says so), or ESC.B polling: ask for the free buffer space and send only what fits;
//   ESC.B is also used, in every mode, to learn how far the device has consumed the job, and
//   to keep no more than the device's buffer size in flight (so answers are never stuck
//   behind kilobytes queued in a pty or the kernel's UART buffer);
//   ESC.E (extended error) is checked once the setup lines are consumed, and at the end;
//   "OA;" after the line that ends a mark (every ~16 lines) and after the last line: its answer
//   proves every line before it was executed (certain, for the journal), and a job is complete
//   only when the last one was answered.
#pragma once
#include <string>
#include <vector>

#include "burin/plotter/port.hpp"
#include "burin/plotter/stream.hpp"

namespace burin::plotter {

enum class HpglFlow { port_flow_control, esc_b_polling };

struct HpglOptions {
  HpglFlow flow = HpglFlow::esc_b_polling;
  int reply_timeout_ms = 3000;         // ESC.B / ESC.E must be answered within this: else dead link
  int xoff_reply_timeout_ms = 30000;   // the same with port flow control (an XOFF delays it)
  int query_period_ms = 250;           // progress queries (ESC.B) in port flow control mode
  int margin_bytes = 16;               // keep this much of the device buffer free (ESC.B polling)
  int completion_timeout_ms = 600000;  // the buffer must drain within this at the end
  int stall_ms = 5000;             // ESC.B answers but the free space does not grow this long: stop
  int confirm_timeout_ms = 10000;  // the drained plotter must answer the final OA within this
  std::size_t first_line = 0;      // resume: first job line to send
  std::vector<std::string> preamble{};  // resume: setup lines (IN, IP/SC, SP, PU) sent first
};

StreamReport stream_hpgl(Port& port, const std::vector<machine::OutputLine>& lines,
                         const HpglOptions& options, const StreamHooks& hooks);

// The HP 7475A's ESC.E numbers (0 = none), "unknown I/O error" otherwise (the one HP-GL
// table, machine/hpgl_codes.hpp).
const char* hpgl_io_error_description(int code);

}  // namespace burin::plotter
