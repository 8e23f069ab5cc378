// Layer parameters: data-burin-spacing="2" or a label "torso spacing=2"; both may be used,
// but a key given twice with different values is an error rather than a silent choice.
#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>

#include "burin/base/clean_text.hpp"
#include "svg_geometry.hpp"
#include "svg_shape_params.hpp"

namespace burin::core::svg {

namespace {

using nlohmann::json;

// Defaults for a drawing (a JSON scene must state width, spacing and direction).
constexpr double kDefaultSpacing = 2.0;  // mm
constexpr double kDefaultWidth = 0.35;   // mm, a common technical pen
constexpr double kDefaultAngle = 45.0;   // degrees CCW on the page

double parse_number(const std::string& key, std::string text) {
  if (text.size() > 2 && text.compare(text.size() - 2, 2, "mm") == 0) text.resize(text.size() - 2);
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    throw SvgSyntaxError(key + ": expected a number, got \"" + text + "\"");
  return v;
}

long parse_int(const std::string& key, const std::string& text) {
  long v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw SvgSyntaxError(key + ": expected an integer, got \"" + text + "\"");
  return v;
}

// key=value to its scene JSON key and value.
std::pair<std::string, json> to_scene_key(const std::string& key, const std::string& value) {
  if (key == "spacing" || key == "width" || key == "step") return {key, parse_number(key, value)};
  if (key == "angle") return {"direction", parse_number(key, value)};
  if (key == "pen") return {"pen", parse_int(key, value)};
  if (key == "halo") return {key, parse_number(key, value)};
  // Paper 8.3: marks cut into dashes, a soft mask (docs/engine.md, "Choppiness and soft masks").
  if (key == "choppiness" || key == "feather") return {key, parse_number(key, value)};
  if (key == "occludes") {
    if (value == "yes" || value == "true") return {key, true};
    if (value == "no" || value == "false") return {key, false};
    throw SvgSyntaxError("occludes: expected yes or no, got \"" + value + "\"");
  }
  if (key == "resolution") {
    const std::size_t x = value.find_first_of("x,X");
    if (x == std::string::npos)
      throw SvgSyntaxError("resolution: expected COLSxROWS such as 60x80, got \"" + value + "\"");
    return {"resolution",
            json::array({parse_int(key, value.substr(0, x)), parse_int(key, value.substr(x + 1))})};
  }
  throw SvgSyntaxError(
      "unknown shape parameter \"" + key +
      "\" (expected one of: spacing, width, angle, resolution, pen, step, occludes, "
      "halo, choppiness, feather)");
}

void set_key(json& keys, const std::string& key, const std::string& value) {
  auto [scene_key, v] = to_scene_key(key, value);
  if (keys.contains(scene_key) && keys[scene_key] != v)
    throw SvgSyntaxError(key + " is given twice with different values (label and data-burin-" +
                         key + ")");
  keys[scene_key] = std::move(v);
}

}  // namespace

nlohmann::json document_params(const pugi::xml_node& svg) {
  json keys = json::object();
  if (const pugi::xml_attribute o = svg.attribute("data-burin-occlusion"))
    keys["occlusion"] = clean_text(o.value());
  if (const pugi::xml_attribute h = svg.attribute("data-burin-halo"))
    keys["halo"] = parse_number("data-burin-halo", h.value());
  return keys;
}

bool has_shape_params(const pugi::xml_node& layer) {
  for (const pugi::xml_attribute& a : layer.attributes())
    if (std::string_view(a.name()).rfind("data-burin-", 0) == 0) return true;
  return std::string_view(layer.attribute("inkscape:label").value()).find('=') !=
         std::string_view::npos;
}

ShapeParams shape_params(const pugi::xml_node& layer, int index) {
  ShapeParams p;
  p.keys = json::object();
  for (const pugi::xml_attribute& a : layer.attributes()) {
    const std::string name = a.name();
    if (name.rfind("data-burin-", 0) == 0) set_key(p.keys, name.substr(11), a.value());
  }
  std::istringstream words(layer.attribute("inkscape:label").value());
  for (std::string word; words >> word;) {
    const std::size_t eq = word.find('=');
    if (eq == std::string::npos)
      p.name += (p.name.empty() ? "" : " ") + word;
    else
      set_key(p.keys, word.substr(0, eq), word.substr(eq + 1));
  }
  if (p.name.empty()) p.name = layer.attribute("id").value();
  if (p.name.empty()) p.name = "shape " + std::to_string(index + 1);
  p.name = clean_text(p.name);  // a label is any bytes; the scene's name is printable UTF-8
  if (!p.keys.contains("spacing")) p.keys["spacing"] = kDefaultSpacing;
  if (!p.keys.contains("width")) p.keys["width"] = kDefaultWidth;
  if (!p.keys.contains("direction")) p.keys["direction"] = kDefaultAngle;
  return p;
}

}  // namespace burin::core::svg
