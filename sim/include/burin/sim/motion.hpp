// What the interpreters hand to a device's planner, and what the device finally executed.
#pragma once
#include <string>

#include "burin/base/geometry.hpp"

namespace burin::sim {

struct Vec3 {
  double x = 0, y = 0, z = 0;  // machine units (G-code: mm; HPGL: plotter units, z unused)
};

// One planner block. Moves carry their own pen state so the raster needs no modal replay.
struct Block {
  enum class Kind { move, dwell, pause };  // pause: M0, feed hold until cycle start '~'
  Kind kind = Kind::move;
  long source_line = 0;   // 1-based received line that commanded it
  Vec3 from, to;          // move: machine position before/after
  double feed = 0;        // move: mm/min (HPGL: plotter units/s are converted by the device)
  bool rapid = false;     // G0 / HPGL pen-up travel
  bool pen_down = false;  // move: pen touches the paper along the whole move
  int pen = 1;            // pen number (HPGL SPn; G-code: the profile's first pen)
  double seconds = 0;     // dwell: G4 P / pen settling time
};

// One executed move as the log and the raster see it.
struct ExecutedMove {
  long source_line = 0;
  bool pen_down = false;
  int pen = 1;
  Vec2 from, to;  // machine XY
};

// A finished move block as the log and the raster see it: XY moves, and zero-length pen-down
// moves (the pen touching the paper leaves a dot). False for dwells, pauses and Z-only lifts.
inline bool executed_move_of(const Block& b, ExecutedMove& out) {
  if (b.kind != Block::Kind::move) return false;
  if (!b.pen_down && b.from.x == b.to.x && b.from.y == b.to.y) return false;
  out = ExecutedMove{b.source_line, b.pen_down, b.pen, {b.from.x, b.from.y}, {b.to.x, b.to.y}};
  return true;
}

}  // namespace burin::sim
