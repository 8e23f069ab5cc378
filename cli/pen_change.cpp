#include "pen_change.hpp"

#include <unistd.h>

#include <cstdio>

namespace burin::cli {

using namespace burin::core;   // scenes, marks, fields and the engine
using namespace burin::gcode;  // the planner and the writers

namespace bp = burin::plotter;

std::vector<std::string> pen_changes(const Plan& plan, const MachineProfile& machine) {
  std::vector<std::string> out;
  int pen = -1;
  for (const PenPath& p : plan.paths) {  // as the G-code writer walks them
    if (p.points.empty() || p.pen == pen) continue;
    if (pen != -1)
      out.push_back("pen " + std::to_string(p.pen) + " (" + machine.pen(p.pen).name + ")");
    pen = p.pen;
  }
  return out;
}

PenChangeWait::PenChangeWait(std::vector<std::string> pens, std::size_t done, double limit_s,
                             bool keyboard)
    : pens_(std::move(pens)), next_(done), limit_s_(limit_s), keyboard_(keyboard) {}

void PenChangeWait::paused() {
  const std::string pen = next_ < pens_.size() ? pens_[next_] : "the next pen";
  ++next_;
  waiting_ = true;
  since_ = Clock::now();
  if (keyboard_)
    std::fprintf(stderr, "pen change: load %s, then press space to continue (q stops)\n",
                 pen.c_str());
  else
    std::fprintf(stderr,
                 "pen change: load %s, then continue with kill -USR2 %ld (kill -TERM stops)\n",
                 pen.c_str(), long(::getpid()));
  if (limit_s_ > 0)
    std::fprintf(stderr, "  (burin stops if not continued within %.0f s)\n", limit_s_);
  std::fflush(stderr);
}

bp::ControlRequest PenChangeWait::filter(bp::ControlRequest r) {
  if (r == bp::ControlRequest::resume || r == bp::ControlRequest::toggle ||
      r == bp::ControlRequest::abort)
    waiting_ = false;
  if (waiting_ && limit_s_ > 0 &&
      std::chrono::duration<double>(Clock::now() - since_).count() >= limit_s_) {
    waiting_ = false;
    std::fprintf(stderr,
                 "burin: nobody continued after the pen change within %.0f s "
                 "(--pause-limit): stopping\n",
                 limit_s_);
    return bp::ControlRequest::abort;
  }
  return r;
}

}  // namespace burin::cli
