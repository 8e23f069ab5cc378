// libFuzzer: any byte string given to the SVG importer either imports or fails with InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "burin/base/error.hpp"
#include "burin/core/svg_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    burin::core::parse_svg_scene(text, "fuzz.svg");
  } catch (const burin::InputError&) {
  }
  return 0;
}
