// Reading scenes: JSON version 1 (docs/scene-format.md) or an Inkscape SVG drawing
// (docs/inkscape.md). Throws burin::InputError naming file, place and what was expected.
#pragma once
#include <string>

#include "burin/core/scene.hpp"
#include "burin/core/svg_import.hpp"

namespace burin::core {

// Dispatches on the extension: .svg -> import_svg_scene, .png/.jpg/.jpeg -> picture_scene()
// (tone_target.hpp, A4 and a 0.3 mm nib), anything else -> load_scene_json.
// Shapes' "ops" recipes are replayed here, so the returned scene is ready for the engine.
// `svg` says how a drawing is read (layers or auto, the pens auto mode maps colours to).
Scene load_scene(const std::string& path, const SvgImportOptions& svg = {});
Scene load_scene_json(const std::string& path);
Scene parse_scene_json(const std::string& text, const std::string& source_name);
Scene import_svg_scene(const std::string& path);

}  // namespace burin::core
