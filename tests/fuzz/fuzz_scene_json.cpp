// libFuzzer: any byte string given to the scene loader either loads or fails with InputError;
// nothing else (crash, hang, other exception) is acceptable.
#include <cstddef>
#include <cstdint>
#include <string>

#include "burin/base/error.hpp"
#include "burin/core/scene_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    burin::core::parse_scene_json(text, "fuzz.json");
  } catch (const burin::InputError&) {
  }
  return 0;
}
