// The EBB's version query (ebb_streamer.hpp): what a session asks first, and what `burin plot`
// asks before it writes the job (the firmware picks LM or SM, docs/ebb.md).
#include <algorithm>
#include <string>

#include "burin/plotter/ebb_streamer.hpp"
#include "elapsed.hpp"

namespace burin::plotter {

PortStatus ebb_firmware_version(Port& port, int timeout_ms, std::string* version,
                                std::string* message, bool* legacy) {
  using detail::Clock;
  auto failed = [&](PortStatus s) {
    *message = std::string(port_status_description(s)) + ": " + port.last_error();
    return s;
  };
  port.flush();
  // A CR ends whatever half command an earlier session left in the board's buffer; what it
  // answers to that is read and dropped.
  PortStatus s = port.write("\r", timeout_ms);
  if (s != PortStatus::ok) return failed(s);
  std::string in;
  char buf[256];
  for (;;) {
    std::size_t got = 0;
    s = port.read(buf, sizeof buf, 100, &got);
    if (s == PortStatus::timeout) break;
    if (s != PortStatus::ok) return failed(s);
  }
  s = port.write("V\r", timeout_ms);
  if (s != PortStatus::ok) return failed(s);
  const auto start = Clock::now();
  for (;;) {
    const std::size_t nl = in.find('\n');
    if (nl != std::string::npos) {
      std::string line = in.substr(0, nl);
      in.erase(0, nl + 1);
      while (!line.empty() && (line.back() == '\r' || line.front() == '\r'))
        line.erase(line.back() == '\r' ? line.size() - 1 : 0, 1);
      const std::size_t at = line.find("Firmware Version ");
      if (at != std::string::npos) {
        *version = line.substr(at + 17);
        if (legacy) *legacy = line.rfind("V,", 0) != 0;
        return PortStatus::ok;
      }
      if (!line.empty() && line != "OK") {
        *message = "'" + line + "' is not an EBB version answer";
        return PortStatus::timeout;
      }
      continue;
    }
    const int left = timeout_ms - int(detail::ms_since(start));
    if (left <= 0) {
      *message =
          "no answer to V within " + std::to_string(timeout_ms) + " ms: is this an EiBotBoard?";
      return PortStatus::timeout;
    }
    std::size_t got = 0;
    s = port.read(buf, sizeof buf, std::min(left, 50), &got);
    if (s == PortStatus::ok)
      in.append(buf, got);
    else if (s != PortStatus::timeout)
      return failed(s);
  }
}

}  // namespace burin::plotter
