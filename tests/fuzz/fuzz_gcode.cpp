// libFuzzer: arbitrary bytes into the G-code interpreter (line by line) and into the GRBL
// device (as serial input, with time advancing). Must not crash, hang or grow without bound.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "burin/sim/gcode_interpreter.hpp"
#include "feed_device.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  static const burin::MachineProfile profile = [] {
    burin::MachineProfile m;
    m.name = "fuzz-grbl";
    return m;
  }();
  burin::sim::GcodeInterpreter gcode(profile);
  std::vector<burin::sim::Block> blocks;
  std::size_t start = 0;
  long line = 0;
  while (start <= input.size()) {
    std::size_t end = input.find('\n', start);
    if (end == std::string_view::npos) end = input.size();
    blocks.clear();
    gcode.execute(input.substr(start, end - start), ++line, blocks);
    start = end + 1;
  }
  feed_device(profile, input, 16);
  return 0;
}
