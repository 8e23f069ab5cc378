#include "burin/plotter/path_watch.hpp"

#include <algorithm>
#include <cmath>

namespace burin::plotter {

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  const double t = len2 > 0 ? std::fmin(1.0, std::fmax(0.0, dot(p - a, d) / len2)) : 0.0;
  return distance(p, a + d * t);
}

void PathWatch::add(const machine::LineMeaning& line) {
  if (line.path_lost) lost_ = true;
  Segment s;
  s.from = pos_;
  const bool start_known = pos_known_;
  if (!line.moves.empty()) {
    pos_ = line.moves.back();  // a GRBL line commands one move
    pos_known_ = line.target_known;
  }
  s.to = pos_;
  s.known = !lost_ && start_known && pos_known_;
  segments_.push_back(s);
}

double PathWatch::distance(Vec2 p, std::size_t first, std::size_t last) const {
  if (segments_.empty() || first > last) return -1;
  last = std::min(last, segments_.size() - 1);
  double best = INFINITY;
  for (std::size_t i = first; i <= last; ++i) {
    const Segment& s = segments_[i];
    if (!s.known) return -1;
    best = std::min(best, segment_distance(p, s.from, s.to));
  }
  return best;
}

}  // namespace burin::plotter
