// Planned pen paths: what the writers turn into G-code / HPGL / SVG.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/gcode/placement.hpp"
#include "burin/machine/output_line.hpp"

namespace burin::gcode {

struct PenPath {
  int pen = 1;               // pen / layer number
  int mark = -1;             // index of the source mark (into the marks vector given to plan)
  std::vector<Vec2> points;  // pen-down polyline, paper mm (placed: see Plan::placement)
  std::vector<double> z;     // optional, per point: pen depth in mm (Z-pressure mode), else empty
  // Starts within merge_tolerance of where the previous path (same pen) ended: the writers keep
  // the pen down and draw the short connecting move instead of lifting (merged pen paths).
  bool joined = false;
};

struct PlanStats {
  double pen_down_mm = 0;
  double pen_up_mm = 0;
  std::size_t pen_lifts = 0;
  double estimated_seconds = 0;
  // Pen-up travel (mm) of plain greedy nearest neighbour on the same mark units, the baseline
  // the improvement is measured against (pen_up_mm itself when ordering is off).
  double greedy_pen_up_mm = 0;
};

struct Plan {
  std::vector<PenPath> paths;  // in plotting order; pens grouped; paper mm (placed)
  PlanStats stats;
  Placement placement;  // how the scene went onto the sheet; the writers' paper
};

// One line of writer output with the mark it draws and its meaning: the machine layer's type,
// shared with the streamers and the simulator.
using machine::OutputLine;

}  // namespace burin::gcode
