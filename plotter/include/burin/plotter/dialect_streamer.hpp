// The streaming layer's part of a dialect (machine/dialect.hpp tells the whole unit): how a
// job goes over the link to the device, and what a resumed job sends first. Every dialect
// implements all of it; plotter/src/dialects.cpp is this layer's one switch.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "burin/machine/profile.hpp"
#include "burin/plotter/port.hpp"
#include "burin/plotter/stream.hpp"

namespace burin::plotter {

// What the user sets for a stream, whatever the dialect; a dialect ignores what it has no use
// for (docs/streaming.md says which applies where).
struct StreamSettings {
  std::size_t first_line = 0;  // resume: the first job line to send (0 = the whole job)
  machine::Flow flow = machine::Flow::none;  // the handshake the port was opened with
  int stall_ms = 0;            // device answers but consumes nothing this long: stop; 0 = default
  bool send_response = false;  // GRBL: one line at a time instead of character counting
  bool skip_errors = false;    // GRBL: count and pass over error:N instead of stopping
  int rx_budget = 0;           // GRBL: bytes in flight at most; 0 = the profile's rx_budget
  double path_tolerance_mm = 0.5;  // GRBL: a status position this far off the held path stops
                                   // the job (a corrupted line); 0 = no check
  int status_period_ms = 250;      // GRBL: ms between '?' status polls
  bool unlock = false;             // GRBL: send $X first (clears an alarm lock)
};

class DialectStreamer {
 public:
  virtual ~DialectStreamer() = default;
  virtual machine::Dialect dialect() const = 0;
  // Streams lines[settings.first_line..] to the device on `port`, after the resume preamble
  // when first_line > 0. Never throws; the report says how it ended.
  virtual StreamReport stream(Port& port, const std::vector<machine::OutputLine>& lines,
                              const machine::MachineProfile& m, const StreamSettings& settings,
                              const StreamHooks& hooks) const = 0;
  // What the device says of itself where the protocol tells (EBB: V, its firmware's move
  // syntax) adjusts the profile the job is written for: true if `m` changed, so the job must
  // be written again for this device (*note says why). GRBL and HP-GL: nothing to ask.
  virtual bool for_device(Port& port, machine::MachineProfile& m, std::string* note) const = 0;
  // The line a resumed job restarts at, given the lines certainly executed (`certain`):
  // GRBL and HP-GL start again at the first unfinished mark (journal.hpp resume_line); EBB
  // at `certain` itself (its resume draws the rest of a move the board stopped inside).
  virtual std::size_t resume_line(const std::vector<machine::OutputLine>& lines,
                                  std::size_t certain) const = 0;
  // What the device needs before the job can continue at line `first`: the state the job had
  // reached (from the lines' meaning), with the pen up.
  virtual std::vector<std::string> resume_preamble(const std::vector<machine::OutputLine>& lines,
                                                   std::size_t first,
                                                   const machine::MachineProfile& m) const = 0;
};

// This layer's registry: one switch (plotter/src/dialects.cpp).
const DialectStreamer& dialect_streamer(machine::Dialect dialect);

}  // namespace burin::plotter
