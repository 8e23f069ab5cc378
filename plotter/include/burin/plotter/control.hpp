// Pause / resume / abort from the user, as ControlRequests for the streamers:
//   keyboard (stdin is an interactive terminal): space toggles pause (GRBL feed hold '!') and
//   resume ('~'); q, Ctrl-C or Esc abort (hold, soft reset, pen up);
//   signals (always): SIGINT, SIGTERM, SIGHUP abort; SIGTSTP or SIGUSR1 pause; SIGCONT or
//   SIGUSR2 resume. SIGTSTP is caught, so Ctrl-Z (or kill -TSTP) pauses the plotter without
//   stopping burin.
#pragma once
#include <memory>

#include "burin/plotter/stream.hpp"

namespace burin::plotter {

class JobControl {
 public:
  // Installs the signal handlers; with use_keyboard and a terminal on stdin, puts the terminal
  // into non-canonical, no-echo, no-signal mode. One JobControl at a time per process.
  explicit JobControl(bool use_keyboard);
  ~JobControl();  // restores the terminal and the previous handlers
  JobControl(const JobControl&) = delete;
  JobControl& operator=(const JobControl&) = delete;

  ControlRequest poll();  // the oldest pending request, or none
  bool keyboard() const { return keyboard_; }

 private:
  struct Saved;
  std::unique_ptr<Saved> saved_;
  bool keyboard_ = false;
};

}  // namespace burin::plotter
