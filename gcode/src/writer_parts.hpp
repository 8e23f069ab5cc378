// Private to the planning layer: each dialect's DialectWriter, for the registry, and what the
// dialects share of the time estimate.
#pragma once
#include "burin/gcode/dialect_writer.hpp"

namespace burin::gcode {

const DialectWriter& grbl_writer();  // grbl_dialect.cpp
const DialectWriter& hpgl_writer();  // hpgl_dialect.cpp
const DialectWriter& ebb_writer();   // ebb_dialect.cpp

// The acceleration-aware trapezoid model (estimate.cpp) with the dialect's pen lift and drop
// times in seconds.
double trapezoid_seconds(const Plan& plan, const MachineProfile& m, double lift_s, double drop_s);

// How far [lo, hi] sticks out of [min, max]; the larger side, 0 if inside.
double excess(double lo, double hi, double min, double max);
// "12.5 mm"
std::string mm_text(double v);
// "1.2 mm along x and 0.5 mm along y" for the excesses above the slack.
std::string along_text(double ex, double ey, const char* x, const char* y, double slack);

}  // namespace burin::gcode
