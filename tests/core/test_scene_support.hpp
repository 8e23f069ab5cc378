// Helpers for the scene-loader tests: small scenes as text, and the message of a failed load.
#pragma once
#include <string>

#include "burin/base/error.hpp"
#include "burin/core/scene_io.hpp"

namespace burin::test {

// A one-shape scene on a 200 x 200 canvas; `shape_keys` is spliced into the shape object.
inline std::string one_shape(const std::string& shape_keys,
                             const std::string& mask = "[[[0,0],[100,0],[100,100],[0,100]]]") {
  return R"({"burin": 1, "canvas": {"width": 200, "height": 200}, "shapes": [{"name": "sq", "mask": )" +
         mask + ", " + shape_keys + "}]}";
}

inline std::string simple_shape(const std::string& extra = "") {
  return one_shape(R"("width": 0.5, "spacing": 2, "direction": 0)" + extra);
}

// The InputError message of parsing `text` as `file`, or "" when it loads.
inline std::string load_error(const std::string& text, const std::string& file = "scene.json") {
  try {
    core::parse_scene_json(text, file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace burin::test
