// What the GRBL and HPGL sessions share: the port, the hooks, the report being filled, and
// how a session ends with a status.
#pragma once
#include <algorithm>
#include <string>
#include <vector>

#include "burin/plotter/port.hpp"
#include "burin/plotter/stream.hpp"

namespace burin::plotter::detail {

class SessionBase {
 protected:
  SessionBase(Port& port, const std::vector<machine::OutputLine>& lines, std::size_t first_line,
              const StreamHooks& hooks)
      : port_(port), lines_(lines), hooks_(hooks) {
    report_.lines_total = lines.size();
    report_.lines_acked = report_.lines_certain = std::min(first_line, lines.size());
  }
  void log(const std::string& s) {
    if (hooks_.on_log) hooks_.on_log(s);
  }
  // Ends the session with status and message; false, so callers can `return stop(...)`.
  bool stop(StreamStatus status, std::string message) {
    report_.status = status;
    report_.message = std::move(message);
    return false;
  }
  bool port_failed(PortStatus s) {
    return stop(
        s == PortStatus::disconnected ? StreamStatus::disconnected : StreamStatus::port_error,
        std::string(port_status_description(s)) + ": " + port_.last_error());
  }

  Port& port_;
  const std::vector<machine::OutputLine>& lines_;
  const StreamHooks& hooks_;
  StreamReport report_;
};

}  // namespace burin::plotter::detail
