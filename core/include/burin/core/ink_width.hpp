// The ink a spine point's width lays down, one rule for the host's marks (owned_mark(),
// hatch.cpp) and the MCU's (firmware/src/gcode_out.cpp, main.cpp), so their passes agree.
// Freestanding: the firmware includes it.
#pragma once

namespace burin::core {

// A negative width (a tone layer's cells where it is not needed) means no ink, like 0.
inline double ink_width(double w) {
  return w < 0 ? 0.0 : w;
}

}  // namespace burin::core
