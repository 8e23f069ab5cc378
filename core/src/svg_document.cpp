// The document frame of an SVG: width/height and viewBox (with preserveAspectRatio) map user
// units to scene millimetres, and the document size is the canvas (docs/inkscape.md).
#include <algorithm>
#include <string>

#include "svg_document.hpp"

namespace burin::core::svg {

namespace {

// preserveAspectRatio (SVG 1.1 7.8): alignment fractions and meet/slice, or "none".
struct Aspect {
  bool none = false, slice = false;
  double ax = 0.5, ay = 0.5;
};

Aspect parse_aspect(std::string_view text) {
  Aspect a;
  if (text.find("none") != std::string_view::npos) a.none = true;
  if (text.find("slice") != std::string_view::npos) a.slice = true;
  if (text.find("xMin") != std::string_view::npos) a.ax = 0;
  if (text.find("xMax") != std::string_view::npos) a.ax = 1;
  if (text.find("YMin") != std::string_view::npos) a.ay = 0;
  if (text.find("YMax") != std::string_view::npos) a.ay = 1;
  return a;
}

}  // namespace

Frame document_frame(const pugi::xml_node& svg) {
  const pugi::xml_attribute w = svg.attribute("width"), h = svg.attribute("height");
  const pugi::xml_attribute vb = svg.attribute("viewBox");
  Frame f;
  double vx = 0, vy = 0, vw = 0, vh = 0;
  if (vb) {
    const std::vector<double> v = parse_number_list(vb.value());
    if (v.size() != 4 || !(v[2] > 0 && v[3] > 0))
      throw SvgSyntaxError(
          "viewBox must be four numbers \"min-x min-y width height\" with a "
          "positive size, got \"" +
          std::string(vb.value()) + "\"");
    vx = v[0], vy = v[1], vw = v[2], vh = v[3];
  }
  auto size_mm = [](const pugi::xml_attribute& a, const char* name) {
    try {
      const double mm = parse_length(a.value()) * kMmPerPx;
      if (!(mm > 0)) throw SvgSyntaxError("must be positive");
      return mm;
    } catch (const SvgSyntaxError& e) {
      throw SvgSyntaxError(std::string("attribute ") + name + " of <svg>: " + e.what());
    }
  };
  if (w && h) {
    f.width_mm = size_mm(w, "width");
    f.height_mm = size_mm(h, "height");
  } else if (vb) {
    // No absolute size: a user unit is a CSS pixel, as browsers render it.
    f.width_mm = vw * kMmPerPx;
    f.height_mm = vh * kMmPerPx;
  } else {
    throw SvgSyntaxError("<svg> needs width and height (e.g. 210mm) or a viewBox");
  }
  if (!vb) {
    f.to_mm = {kMmPerPx, 0, 0, kMmPerPx, 0, 0};
    return f;
  }
  const Aspect a = parse_aspect(svg.attribute("preserveAspectRatio").value());
  double sx = f.width_mm / vw, sy = f.height_mm / vh;
  if (!a.none) sx = sy = a.slice ? std::max(sx, sy) : std::min(sx, sy);
  const double tx = (f.width_mm - vw * sx) * a.ax - vx * sx;
  const double ty = (f.height_mm - vh * sy) * a.ay - vy * sy;
  f.to_mm = {sx, 0, 0, sy, tx, ty};
  if (const pugi::xml_attribute t = svg.attribute("transform"))
    f.to_mm = f.to_mm * parse_transform(t.value());
  return f;
}

bool is_hidden(const pugi::xml_node& el) {
  if (std::string_view(el.attribute("display").value()) == "none") return true;
  std::string style = el.attribute("style").value();
  style.erase(std::remove_if(style.begin(), style.end(), [](char c) { return c == ' '; }),
              style.end());
  return style.find("display:none") != std::string::npos;
}

std::string describe(const pugi::xml_node& el) {
  const char* id = el.attribute("id").value();
  if (*id) return "element \"" + std::string(id) + "\"";
  // Without an id, the line-independent XPath-like position still finds it.
  std::string path;
  for (pugi::xml_node n = el; n && n.type() == pugi::node_element; n = n.parent()) {
    int index = 1;
    for (pugi::xml_node s = n.previous_sibling(n.name()); s; s = s.previous_sibling(n.name()))
      ++index;
    path = "/" + std::string(n.name()) + "[" + std::to_string(index) + "]" + path;
  }
  return "element " + path;
}

}  // namespace burin::core::svg
