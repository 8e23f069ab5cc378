// libFuzzer: arbitrary bytes into the HP-GL interpreter and into the HP 7475A device (buffer,
// ESC . sequences, XON/XOFF). Must not crash, hang or grow without bound.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "burin/sim/hpgl_interpreter.hpp"
#include "feed_device.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  static const burin::MachineProfile profile = [] {
    burin::MachineProfile m;
    m.name = "fuzz-7475a";
    m.dialect = burin::Dialect::hpgl;
    m.rx_buffer = 1024;
    m.flow_control = burin::machine::Flow::xon_xoff;
    return m;
  }();
  burin::sim::HpglInterpreter hpgl(profile);
  std::vector<burin::sim::Block> blocks;
  hpgl.execute_text(input, 1, blocks);
  feed_device(profile, input, 32);
  return 0;
}
