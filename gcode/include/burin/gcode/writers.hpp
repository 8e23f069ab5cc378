// Plan -> GRBL G-code, HPGL, vpype-compatible SVG (docs/profiles.md for the machine mapping).
// Every OutputLine carries the index of the mark it draws (-1 for setup, pen changes, footer)
// and what it does (machine/output_line.hpp); the lines of one mark (travel into it, pen down,
// drawing, lifts between its own pieces) are contiguous, so a streamer can journal
// acknowledged marks and resume after one. write_job() (dialect_writer.hpp) picks the writer
// of the profile's dialect.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "burin/gcode/penpath.hpp"
#include "burin/machine/profile.hpp"

namespace burin::gcode {

// Stable numbers; descriptions in writer_status_description().
enum class WriterStatus : int {
  ok = 0,
  outside_paper = 1,    // a point lies outside the paper
  outside_travel = 2,   // a mapped point lies outside the machine's travel
  outside_device = 3,   // HPGL: outside the paper's plotter-unit window (hard clip)
  wrong_dialect = 4,    // e.g. HPGL requested for a GRBL profile
  line_too_long = 5,    // a G-code line would exceed GRBL's 80-character buffer
  outside_margins = 6,  // on the paper but inside its margins (--margin, [[paper]] margin)
};
const char* writer_status_description(WriterStatus status);

// Checks that every point of the plan fits its sheet (plan.placement.paper) inside the
// margins and the machine (for HPGL: the sheet's device window). On failure, *message says by
// how much, in mm, along which axis, and which layout option would make it fit.
WriterStatus check_plan_fits(const Plan& plan, const MachineProfile& machine, std::string* message);

// On the plan's sheet (plan.placement). Throw std::runtime_error("refusing to plot: ...")
// when the plan does not fit, with check_plan_fits()'s message; InputError for a profile of
// another dialect.
std::vector<OutputLine> write_gcode(const Plan& plan, const MachineProfile& machine);
std::vector<OutputLine> write_hpgl(const Plan& plan, const MachineProfile& machine);
// Sheet-sized, one inkscape layer per pen (label "pen N", id "layerN"), stroke width = the
// pen's nib width (the real pen: not scaled with the drawing), mm.
void write_plan_svg(const Plan& plan, const MachineProfile& machine, std::ostream& out);

// The profile's fixed GRBL lines for a device that writes the moves itself (the firmware's
// G-code co-processor, docs/firmware.md), as write_gcode() writes them from a fresh modal
// state, '\n'-separated: start (units, absolute, pen up), pen down, pen up, end (home).
// Throws as write_gcode() does when the plan does not fit.
struct GrblFixedLines {
  std::string start, pen_down, pen_up, end;
};
GrblFixedLines grbl_fixed_lines(const Plan& plan, const MachineProfile& machine);

using machine::byte_count;
using machine::save_lines;

}  // namespace burin::gcode
