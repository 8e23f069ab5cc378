// What every streamer shares: the job lines, the outcome status (stable numbers, description
// table), the report, and the hooks through which the caller journals, shows progress and
// pauses / aborts. The plotter module knows nothing of scenes or marks beyond a mark id and
// the meaning of each line.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "burin/machine/output_line.hpp"

namespace burin::plotter {

enum class StreamStatus : int {
  ok = 0,
  device_error = 1,    // error:N from GRBL, or an HPGL error from ESC.E
  alarm = 2,           // ALARM:N: the device stopped all motion
  device_reset = 3,    // a banner mid-job: the device restarted, everything in flight is lost
  disconnected = 4,    // POLLHUP / EIO: unplugged or the far end closed
  no_response = 5,     // no reply to status polls within the dead-link time
  garbled_reply = 6,   // a reply that is not in the protocol: acknowledgements are uncertain
  aborted = 7,         // the user aborted (q, Ctrl-C, SIGINT)
  connect_failed = 8,  // no banner / no answer while connecting
  port_error = 9,      // any other port failure
  stalled = 10,        // lines outstanding, the device answers polls but consumes nothing more
  off_path = 11,       // GRBL: a status position off the path of the lines the device holds
  unconfirmed = 12,    // everything sent, but the device did not confirm it executed the end
  paused = 13,         // the device's pause button (EBB PRG): stopped with the pen up
  power_lost = 14,     // the device reports its motor power failed (EBB QG bit 6)
};
const char* stream_status_description(StreamStatus status);

// A request from the user, polled by the streamer between reads. toggle (the space key):
// resume if paused (by the user or by the program, e.g. M0 for a pen change), else pause.
enum class ControlRequest { none, pause, resume, toggle, abort };

struct StreamReport {
  StreamStatus status = StreamStatus::ok;
  std::string message;             // one line for the user, empty when ok
  std::size_t lines_total = 0;     // job lines (excluding the resume preamble)
  std::size_t lines_acked = 0;     // job lines acknowledged (absolute index one past the last)
  std::size_t lines_certain = 0;   // job lines certainly executed (index one past the last)
  long failed_line = -1;           // 0-based job line index of the error, -1 if none
  std::string failed_text;         // that line's text
  int device_code = 0;             // N of error:N / ALARM:N, HPGL error number
  std::size_t errors_skipped = 0;  // error:N replies passed over with --on-error continue
  std::size_t bytes_sent = 0;      // job bytes written (incl. newlines)
  double seconds = 0;              // wall time of the whole session (connect to the end)
  double stream_seconds = 0;       // from the first job byte written to the last job line acked
  std::size_t rx_buffer = 0;       // bytes, as read from $I or the profile
};

struct StreamHooks {
  // Called whenever the acknowledged / certainly-executed counts grow (absolute job indices).
  std::function<void(std::size_t acked, std::size_t certain)> on_progress;
  // Returns the user's pending request (none if nothing happened). May be empty.
  std::function<ControlRequest()> poll_control;
  // The device holds the program (M0, a pen change) until the user resumes it. May be empty.
  std::function<void()> on_program_pause;
  // Diagnostics for --verbose (one line each, no newline).
  std::function<void(const std::string&)> on_log;
};

}  // namespace burin::plotter
