// The XY path a GRBL job commands, line by line, so that a status report's position can be
// checked against the lines the device holds. GRBL has no checksum: a byte lost inside a
// coordinate turns "X104.804" into "X14.804" or "X10.804", the line is still valid G-code, the
// device acknowledges it and draws a stray pen-down stroke. Its status reports are the only
// evidence: a position farther than a tolerance from every segment the device may be executing
// (lines acknowledged but not finished, plus those in flight) is not on the job's path.
//
// It follows each line's meaning (machine::LineMeaning: the writer's own, or for bare text the
// one GRBL reader's, which follows G0/G1, G90/G91 and G20/G21): its XY targets in machine mm.
// A line whose path the reader does not follow (path_lost: arcs, G28/G30, G53, G92, G10, $J=
// jogs) makes the path unknown from that line on, and a target not yet known (target_known)
// leaves its segment unknown: no check is made over an unknown segment, so the watch can miss,
// never cry wolf.
#pragma once
#include <cstddef>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/machine/output_line.hpp"

namespace burin::plotter {

// Distance (mm) from p to the segment a-b (to a when a == b).
double segment_distance(Vec2 p, Vec2 a, Vec2 b);

class PathWatch {
 public:
  // Appends the next line in send order (index = number of lines added before it).
  void add(const machine::LineMeaning& line);
  std::size_t size() const { return segments_.size(); }
  // True if line i moves the pen in XY, or may (its path is unknown): GRBL plans a block for
  // it. Lines that do not move (M3, G4, a move to where the pen is) take no planner block.
  bool moves(std::size_t i) const {
    return !segments_[i].known || !(segments_[i].from == segments_[i].to);
  }
  // Distance (mm, work coordinates) from p to the path of lines first..last (inclusive): each
  // line's segment from where the previous one ended to where it ends. Negative when part of
  // that path is unknown (no start position yet, or a line the watch does not follow).
  double distance(Vec2 p, std::size_t first, std::size_t last) const;

 private:
  struct Segment {
    Vec2 from, to;
    bool known = false;
  };
  std::vector<Segment> segments_;
  Vec2 pos_{};
  bool pos_known_ = false, lost_ = false;
};

}  // namespace burin::plotter
