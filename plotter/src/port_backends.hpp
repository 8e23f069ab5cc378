// The two backends' open functions (resolved path in, OpenResult out); open_port picks one.
#pragma once
#include <string>

#include "burin/plotter/port.hpp"

namespace burin::plotter::detail {

OpenResult open_termios(const std::string& resolved, const PortSettings& settings);
OpenResult open_libserialport(const std::string& resolved, const PortSettings& settings);

}  // namespace burin::plotter::detail
