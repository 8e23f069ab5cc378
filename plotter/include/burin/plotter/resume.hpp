// What a device needs before a job can continue at line `first` (after a reset, a power
// cycle, or on another day): the writers emit modal words only when they change (motion mode,
// feed, unchanged coordinates are left out), so the state the job had reached by `first` is
// replayed first, with the pen up. The state comes from the lines' meaning; lines without one
// (bare text) are read by the dialect's protocol reader (machine::meaning_of).
#pragma once
#include <string>
#include <vector>

#include "burin/machine/profile.hpp"
#include "burin/plotter/stream.hpp"

namespace burin::plotter {

// GRBL: G21 G90, pen up + dwell, a pen-up move to the last position the job commanded before
// `first`, then its motion mode and feed ("G1 F3000", followed by "G0" if G0 was modal).
// pen_up: "M5", "M3 S0" or "G0 Z5"; pen_up_dwell: "G4 P0.15" or "" for none.
std::vector<std::string> grbl_resume_preamble(const std::vector<machine::OutputLine>& lines,
                                              std::size_t first, const std::string& pen_up,
                                              const std::string& pen_up_dwell);
// The same with the profile's pen lift and dwell (grbl_pen_up_line()).
std::vector<std::string> grbl_resume_preamble(const std::vector<machine::OutputLine>& lines,
                                              std::size_t first, const machine::MachineProfile& m);
// The profile's pen lift as one G-code line: "M5", "M3 S<servo_up>" or "G0 Z<z_up>".
std::string grbl_pen_up_line(const machine::MachineProfile& m);

// HPGL: IN; then the last SP (pen) and VS (velocity) instructions before `first`, then PU;.
std::vector<std::string> hpgl_resume_preamble(const std::vector<machine::OutputLine>& lines,
                                              std::size_t first);

}  // namespace burin::plotter
