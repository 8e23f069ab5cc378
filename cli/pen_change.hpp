// The pen changes a GRBL job holds the program for (M0): which pen to load at each, the prompt
// the user sees, and the bound on the wait (--pause-limit), so no plot waits for ever.
#pragma once
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "burin/gcode/plan.hpp"
#include "burin/machine/profile.hpp"
#include "burin/plotter/stream.hpp"

namespace burin::cli {

// "pen 2 (Pilot red)" for each change the writer makes, in job order.
std::vector<std::string> pen_changes(const gcode::Plan& plan, const MachineProfile& machine);

class PenChangeWait {
 public:
  // `done` changes already behind (a resumed job); limit in seconds, 0 = no limit.
  PenChangeWait(std::vector<std::string> pens, std::size_t done, double limit_s, bool keyboard);
  // The device holds the program: prints "pen change: load ..." (always: someone must act).
  void paused();
  // The user's request, or abort once the wait has lasted the limit.
  plotter::ControlRequest filter(plotter::ControlRequest request);

 private:
  using Clock = std::chrono::steady_clock;
  std::vector<std::string> pens_;
  std::size_t next_;
  double limit_s_;
  bool keyboard_, waiting_ = false;
  Clock::time_point since_;
};

}  // namespace burin::cli
