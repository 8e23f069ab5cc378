// SVG basic shapes (SVG 1.1 section 9) as path data, so one flattener serves every element.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "svg_geometry.hpp"

namespace burin::core::svg {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

double attr_length(const pugi::xml_node& el, const char* name, double fallback) {
  const pugi::xml_attribute a = el.attribute(name);
  if (!a) return fallback;
  try {
    return parse_length(a.value());
  } catch (const SvgSyntaxError& e) {
    throw SvgSyntaxError(std::string("attribute ") + name + ": " + e.what());
  }
}

// Closed elliptical outline from two half arcs (a single arc cannot end where it starts).
std::string ellipse_path(double cx, double cy, double rx, double ry) {
  return "M" + num(cx + rx) + "," + num(cy) + " A" + num(rx) + "," + num(ry) + " 0 0 1 " +
         num(cx - rx) + "," + num(cy) + " A" + num(rx) + "," + num(ry) + " 0 0 1 " + num(cx + rx) +
         "," + num(cy) + " Z";
}

std::string rect_path(const pugi::xml_node& el) {
  const double x = attr_length(el, "x", 0), y = attr_length(el, "y", 0);
  const double w = attr_length(el, "width", 0), h = attr_length(el, "height", 0);
  if (!(w > 0 && h > 0)) throw SvgSyntaxError("rect needs a positive width and height");
  // SVG 1.1 9.2: a missing rx or ry takes the other's value; both are clamped to half the size.
  double rx = attr_length(el, "rx", -1), ry = attr_length(el, "ry", -1);
  if (rx < 0) rx = ry;
  if (ry < 0) ry = rx;
  rx = std::min(std::max(rx, 0.0), w / 2);
  ry = std::min(std::max(ry, 0.0), h / 2);
  if (rx == 0 || ry == 0)
    return "M" + num(x) + "," + num(y) + " H" + num(x + w) + " V" + num(y + h) + " H" + num(x) +
           " Z";
  const std::string corner = " A" + num(rx) + "," + num(ry) + " 0 0 1 ";
  return "M" + num(x + rx) + "," + num(y) + " H" + num(x + w - rx) + corner + num(x + w) + "," +
         num(y + ry) + " V" + num(y + h - ry) + corner + num(x + w - rx) + "," + num(y + h) + " H" +
         num(x + rx) + corner + num(x) + "," + num(y + h - ry) + " V" + num(y + ry) + corner +
         num(x + rx) + "," + num(y) + " Z";
}

std::string points_path(const pugi::xml_node& el, bool close) {
  const std::vector<double> v = parse_number_list(el.attribute("points").value());
  if (v.size() < 4 || v.size() % 2 != 0)
    throw SvgSyntaxError("points needs an even count of at least 4 numbers, got " +
                         std::to_string(v.size()));
  std::string d = "M";
  for (std::size_t i = 0; i < v.size(); i += 2) d += num(v[i]) + "," + num(v[i + 1]) + " ";
  return close ? d + "Z" : d;
}

}  // namespace

double parse_length(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
    text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    text.remove_suffix(1);
  double v = 0;
  const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(begin, text.data() + text.size(), v);
  if (r.ec != std::errc() || !std::isfinite(v))
    throw SvgSyntaxError("expected a length such as 210mm, got \"" + std::string(text) + "\"");
  const std::string_view unit(r.ptr, std::size_t(text.data() + text.size() - r.ptr));
  if (unit.empty() || unit == "px") return v;
  if (unit == "mm") return v / kMmPerPx;
  if (unit == "cm") return v * 10 / kMmPerPx;
  if (unit == "in") return v * 96;
  if (unit == "pt") return v * 96 / 72;
  if (unit == "pc") return v * 96 / 6;
  if (unit == "q" || unit == "Q") return v / 4 / kMmPerPx;
  throw SvgSyntaxError("unsupported length unit \"" + std::string(unit) + "\" in \"" +
                       std::string(text) + "\" (expected mm, cm, in, px, pt, pc or none)");
}

bool is_geometry(std::string_view n) {
  return n == "path" || n == "rect" || n == "circle" || n == "ellipse" || n == "line" ||
         n == "polyline" || n == "polygon";
}

std::vector<Subpath> element_subpaths(const pugi::xml_node& el, const Affine& to_mm, double tol) {
  const std::string_view n = el.name();
  std::string d;
  if (n == "path") {
    return flatten_path(el.attribute("d").value(), to_mm, tol);
  } else if (n == "rect") {
    d = rect_path(el);
  } else if (n == "circle" || n == "ellipse") {
    const double rx = n == "circle" ? attr_length(el, "r", 0) : attr_length(el, "rx", 0);
    const double ry = n == "circle" ? rx : attr_length(el, "ry", 0);
    if (!(rx > 0 && ry > 0)) throw SvgSyntaxError(std::string(n) + " needs a positive radius");
    d = ellipse_path(attr_length(el, "cx", 0), attr_length(el, "cy", 0), rx, ry);
  } else if (n == "line") {
    d = "M" + num(attr_length(el, "x1", 0)) + "," + num(attr_length(el, "y1", 0)) + " L" +
        num(attr_length(el, "x2", 0)) + "," + num(attr_length(el, "y2", 0));
  } else if (n == "polyline" || n == "polygon") {
    d = points_path(el, n == "polygon");
  }
  return flatten_path(d, to_mm, tol);
}

}  // namespace burin::core::svg
