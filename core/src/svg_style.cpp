// Presentation attributes and style="" (a CSS declaration list) of SVG elements, cascaded.
#include "svg_style.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <utility>

#include "svg_geometry.hpp"

namespace burin::core::svg {

namespace {

std::string trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The CSS colour keywords Inkscape's palette and hand-written SVG use most (CSS Color 3 values).
struct Named {
  const char* name;
  unsigned rgb;
};
constexpr Named kNamed[] = {
    {"black", 0x000000},     {"white", 0xffffff},     {"red", 0xff0000},
    {"lime", 0x00ff00},      {"green", 0x008000},     {"blue", 0x0000ff},
    {"yellow", 0xffff00},    {"cyan", 0x00ffff},      {"aqua", 0x00ffff},
    {"magenta", 0xff00ff},   {"fuchsia", 0xff00ff},   {"gray", 0x808080},
    {"grey", 0x808080},      {"silver", 0xc0c0c0},    {"maroon", 0x800000},
    {"olive", 0x808000},     {"navy", 0x000080},      {"purple", 0x800080},
    {"teal", 0x008080},      {"orange", 0xffa500},    {"brown", 0xa52a2a},
    {"pink", 0xffc0cb},      {"gold", 0xffd700},      {"darkgray", 0xa9a9a9},
    {"darkgrey", 0xa9a9a9},  {"lightgray", 0xd3d3d3}, {"lightgrey", 0xd3d3d3},
    {"dimgray", 0x696969},   {"dimgrey", 0x696969},   {"darkred", 0x8b0000},
    {"darkgreen", 0x006400}, {"darkblue", 0x00008b},  {"skyblue", 0x87ceeb},
    {"violet", 0xee82ee},    {"indigo", 0x4b0082},    {"beige", 0xf5f5dc},
    {"tan", 0xd2b48c},       {"khaki", 0xf0e68c},     {"coral", 0xff7f50},
    {"salmon", 0xfa8072},    {"crimson", 0xdc143c},   {"steelblue", 0x4682b4},
};

Rgb from_hex(unsigned v) {
  return {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0};
}

double number(const std::string& property, const std::string& text) {
  double v = 0;
  const std::string t = trim(text);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || !std::isfinite(v))
    throw SvgSyntaxError(property + ": expected a number, got \"" + t + "\"");
  if (r.ptr != t.data() + t.size() && std::string_view(r.ptr) == "%") return v / 100;
  if (r.ptr != t.data() + t.size())
    throw SvgSyntaxError(property + ": expected a number, got \"" + t + "\"");
  return v;
}

double unit_interval(const std::string& property, const std::string& text) {
  return std::clamp(number(property, text), 0.0, 1.0);
}

Paint parse_paint(const std::string& property, const std::string& text, const Paint& current,
                  const std::string& current_colour) {
  const std::string t = trim(text);
  Paint p;
  if (t == "none") return p;
  if (t == "inherit") return current;
  if (t.rfind("url(", 0) == 0) {
    p.kind = Paint::server;
    p.server_id = url_id(t);
    return p;
  }
  try {
    p.kind = Paint::colour;
    p.rgb = parse_colour(lower(t) == "currentcolor" ? current_colour : t);
  } catch (const SvgSyntaxError& e) {
    throw SvgSyntaxError(property + ": " + e.what());
  }
  return p;
}

std::vector<double> parse_dasharray(const std::string& text) {
  const std::string t = trim(text);
  if (t == "none" || t.empty()) return {};
  std::vector<double> out;
  try {
    for (double v : parse_number_list(t)) {
      if (v < 0) throw SvgSyntaxError("a dash length is negative");
      out.push_back(v);
    }
  } catch (const SvgSyntaxError& e) {
    throw SvgSyntaxError("stroke-dasharray: " + std::string(e.what()));
  }
  double sum = 0;
  for (double v : out) sum += v;
  if (!(sum > 0)) return {};  // all zero: a solid line (SVG 1.1 11.4)
  if (out.size() % 2 == 1) {  // an odd list is repeated to make it even
    const std::size_t n = out.size();
    for (std::size_t i = 0; i < n; ++i) out.push_back(out[i]);
  }
  return out;
}

// name: value pairs, presentation attributes first so that style="" wins (CSS specificity).
std::vector<std::pair<std::string, std::string>> declarations(const pugi::xml_node& el) {
  static constexpr const char* kProperties[] = {
      "fill",           "fill-opacity",     "fill-rule",         "stroke",  "stroke-width",
      "stroke-opacity", "stroke-dasharray", "stroke-dashoffset", "opacity", "display",
      "visibility",     "clip-path",        "clip-rule",         "color"};
  std::vector<std::pair<std::string, std::string>> out;
  for (const char* p : kProperties)
    if (const pugi::xml_attribute a = el.attribute(p)) out.emplace_back(p, a.value());
  const std::string style = el.attribute("style").value();
  std::size_t at = 0;
  while (at < style.size()) {
    const std::size_t semi = std::min(style.find(';', at), style.size());
    const std::string item = style.substr(at, semi - at);
    const std::size_t colon = item.find(':');
    if (colon != std::string::npos)
      out.emplace_back(lower(trim(item.substr(0, colon))), trim(item.substr(colon + 1)));
    at = semi + 1;
  }
  return out;
}

}  // namespace

double darkness(const Rgb& c) {
  return std::clamp(1 - (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b), 0.0, 1.0);
}

std::string hex(const Rgb& c) {
  char b[8];
  auto byte = [](double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  std::snprintf(b, sizeof b, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return b;
}

std::string url_id(const std::string& text) {
  std::string t = trim(text);
  if (t.rfind("url(", 0) == 0) {
    const std::size_t close = t.find(')');
    t = trim(t.substr(4, close == std::string::npos ? std::string::npos : close - 4));
    if (t.size() >= 2 && (t.front() == '"' || t.front() == '\'')) t = t.substr(1, t.size() - 2);
  }
  return t.rfind('#', 0) == 0 ? t.substr(1) : "";
}

Rgb parse_colour(const std::string& text) {
  const std::string t = lower(trim(text));
  if (!t.empty() && t[0] == '#') {
    unsigned v = 0;
    const auto r = std::from_chars(t.data() + 1, t.data() + t.size(), v, 16);
    const std::size_t digits = t.size() - 1;
    if (r.ec == std::errc() && r.ptr == t.data() + t.size()) {
      if (digits == 6) return from_hex(v);
      if (digits == 3)
        return from_hex(((v >> 8) & 15) * 0x110000 + ((v >> 4) & 15) * 0x1100 + (v & 15) * 0x11);
    }
  } else if (t.rfind("rgb(", 0) == 0 && t.back() == ')') {
    std::vector<double> c;
    std::string inner = t.substr(4, t.size() - 5);
    std::size_t at = 0;
    while (at <= inner.size() && c.size() < 4) {
      const std::size_t comma = std::min(inner.find(',', at), inner.size());
      const std::string part = trim(inner.substr(at, comma - at));
      const bool percent = !part.empty() && part.back() == '%';
      const double v = number("colour", percent ? part.substr(0, part.size() - 1) : part);
      c.push_back(std::clamp(percent ? v / 100 : v / 255, 0.0, 1.0));
      at = comma + 1;
    }
    if (c.size() == 3) return {c[0], c[1], c[2]};
  } else {
    for (const Named& n : kNamed)
      if (t == n.name) return from_hex(n.rgb);
  }
  throw SvgSyntaxError(
      "expected a colour such as #1a2b3c, rgb(10, 20, 30) or a colour name, got \"" + trim(text) +
      "\"");
}

Style cascade(const Style& parent, const pugi::xml_node& el) {
  Style s = parent;
  s.opacity = parent.opacity;
  s.display = true;
  s.clip_path.clear();
  std::string colour = "black";
  const auto decls = declarations(el);
  for (const auto& [name, value] : decls)
    if (name == "color") colour = value;
  for (const auto& [name, value] : decls) {
    if (value == "inherit") continue;  // the parent's value, which s already holds
    if (name == "fill")
      s.fill = parse_paint(name, value, parent.fill, colour);
    else if (name == "stroke")
      s.stroke = parse_paint(name, value, parent.stroke, colour);
    else if (name == "fill-opacity")
      s.fill_opacity = unit_interval(name, value);
    else if (name == "stroke-opacity")
      s.stroke_opacity = unit_interval(name, value);
    else if (name == "fill-rule")
      s.fill_evenodd = trim(value) == "evenodd";
    else if (name == "clip-rule")
      s.clip_evenodd = trim(value) == "evenodd";
    else if (name == "stroke-width") {
      try {
        s.stroke_width = parse_length(value);
      } catch (const SvgSyntaxError& e) {
        throw SvgSyntaxError("stroke-width: " + std::string(e.what()));
      }
    } else if (name == "stroke-dasharray")
      s.dasharray = parse_dasharray(value);
    else if (name == "stroke-dashoffset")
      s.dashoffset = number(name, value);
    else if (name == "opacity")
      s.opacity = parent.opacity * unit_interval(name, value);
    else if (name == "display")
      s.display = trim(value) != "none";
    else if (name == "visibility")
      s.visible = trim(value) == "visible";
    else if (name == "clip-path")
      s.clip_path = url_id(value);
  }
  return s;
}

}  // namespace burin::core::svg
