// Splits device replies into lines (GRBL ends them with "\r\n", HPGL plotters with "\r"),
// reading from a Port with a timeout. Flow-control bytes (XON/XOFF) never appear in lines.
#pragma once
#include <chrono>
#include <deque>
#include <string>

#include "burin/plotter/port.hpp"

namespace burin::plotter::detail {

class ReplyReader {
 public:
  explicit ReplyReader(Port& port) : port_(port) {}
  // Reads whatever arrives within timeout_ms (returns early once something arrived) and
  // queues complete lines. Returns the port status (timeout is not an error).
  PortStatus pump(int timeout_ms);
  bool has_line() const { return !lines_.empty(); }
  std::string pop_line();
  // Waits up to timeout_ms for one complete line. ok + *line, timeout, or a port failure.
  PortStatus next_line(int timeout_ms, std::string* line);
  std::chrono::steady_clock::time_point last_byte() const { return last_byte_; }
  void clear() {
    lines_.clear();
    partial_.clear();
  }

 private:
  Port& port_;
  std::deque<std::string> lines_;
  std::string partial_;
  std::chrono::steady_clock::time_point last_byte_ = std::chrono::steady_clock::now();
};

// Printable form of device bytes for messages ("ok\x07" -> "ok\\x07").
std::string printable(const std::string& bytes);

}  // namespace burin::plotter::detail
