// Inkscape / SVG drawings to scenes (docs/inkscape.md): one layer or top-level group per
// hatching shape, child paths labelled mask, barrier, guide or source, shape parameters as
// data-burin-* attributes or key=value words in the layer label.
#pragma once
#include <cmath>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "burin/core/scene.hpp"

namespace burin::core {

// How a drawing is read: burin layers (docs/inkscape.md), or any drawing as it is painted
// (docs/any-drawing.md: fills become hatching shapes with their tone, strokes pen lines).
// `detect` reads layers when some path is labelled mask, barrier, guide or source, else auto.
enum class SvgMode { detect, layers, automatic };

// A pen the auto mode may map a colour to (from the machine profile; the CLI fills these in).
struct InkPen {
  int number = 1;
  std::string name = "pen";
  std::string colour = "#000000";  // sRGB hex
  double nib_width = 0.3;          // mm
};

struct SvgImportOptions {
  SvgImportOptions() = default;
  SvgImportOptions(double flattening_tolerance) : tolerance(flattening_tolerance) {}  // NOLINT
  double tolerance = 0.05;  // mm: largest distance between a curve and its flattened polyline
  SvgMode mode = SvgMode::detect;
  std::vector<InkPen> pens;     // auto mode; empty: one black pen of 0.3 mm
  double angle = std::nan("");  // auto mode: hatching angle (degrees CCW on the page) of every
                                // fill without its own; NaN: the document's, else 45
};

// True when the drawing uses burin layers: some visible path is labelled (or has the class or
// id) mask, barrier, guide or source. Such a drawing is read as layers unless --auto.
bool svg_uses_layers(const std::string& svg_text);

// The scene JSON (version 1, docs/scene-format.md) a drawing stands for; validated like a
// scene file, with errors naming the SVG element id. `source_name` names the file in errors.
nlohmann::json svg_to_scene_json(const std::string& svg_text, const std::string& source_name,
                                 const SvgImportOptions& options = {});
nlohmann::json import_svg_json(const std::string& path, const SvgImportOptions& options = {});

// The scene itself (ops replayed), as load_scene(path.svg) returns it; in auto mode with its
// pen lines (strokes) and warnings (colours no pen is near, ignored images and masks).
Scene parse_svg_scene(const std::string& svg_text, const std::string& source_name,
                      const SvgImportOptions& options = {});

// Where a drawing's scene sits in its document, for drawing burin's output back into it (the
// Inkscape extension): the one user-unit conversion the importer itself uses.
struct SvgLayout {
  // Scene mm to the root's user units: x' = a x + c y + e, y' = b x + d y + f (width, height,
  // viewBox and preserveAspectRatio of the <svg>, inverted).
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  std::vector<std::string> shape_ids;  // element id of each scene shape's layer, in scene order
};
SvgLayout svg_layout(const std::string& svg_text, const std::string& source_name,
                     const SvgImportOptions& options = {});

Scene import_svg_scene(const std::string& path, const SvgImportOptions& options);

// Any drawing as painted (auto mode), whatever its labels.
Scene parse_svg_auto(const std::string& svg_text, const std::string& source_name,
                     const SvgImportOptions& options);

// Scene JSON written for people: objects indented, each point list on one line.
void write_scene_json(std::ostream& out, const nlohmann::json& scene);

}  // namespace burin::core
