// Marks JSON and marks SVG writers (burin/core/marks_io.hpp). Numbers are printed with a fixed
// rule (at most 4 decimals, trailing zeros dropped; std::to_chars) so identical marks give
// identical bytes.
#include "burin/core/marks_io.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>

#include "burin/base/error.hpp"
#include "burin/base/number_format.hpp"

namespace burin::core {

namespace {

using nlohmann::json;

// 0.1 µm resolution, no exponent, no "-0": rounded to 4 decimals first, then printed with 4
// decimals (the same bytes the earlier printf rule gave). Below 1e11 mm the rounded value's
// own error (half an ulp, < 8e-6) cannot move its 4th decimal, so the digits of the integer
// round(v * 1e4) are those bytes: printed as integers, 8x fewer instructions than
// std::to_chars with a precision (callgrind, marks JSON of the benchmark square).
void num(std::string& out, double v) {
  const double n = std::round(v * 1e4);
  if (!(std::fabs(n) < 1e15)) {
    append_fixed(out, n / 1e4, 4);
    return;
  }
  long long i = static_cast<long long>(n);
  if (i < 0) {
    out += '-';
    i = -i;
  }
  char buf[24];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, i / 10000).ptr);
  int frac = static_cast<int>(i % 10000), digits = 4;
  if (frac == 0) return;
  while (frac % 10 == 0) {
    frac /= 10;
    --digits;
  }
  out += '.';
  for (int k = digits - 1; k >= 0; --k, frac /= 10) buf[k] = static_cast<char>('0' + frac % 10);
  out.append(buf, static_cast<std::size_t>(digits));
}
std::string num(double v) {
  std::string s;
  num(s, v);
  return s;
}

// 15 digits of a matrix entry: rounding moves no mark by a nanometre on any sheet.
std::string full(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v == 0 ? 0.0 : v);  // no "-0"
  return buf;
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '&')
      out += "&amp;";
    else if (ch == '<')
      out += "&lt;";
    else if (ch == '"')
      out += "&quot;";
    else
      out += ch;
  }
  return out;
}

Vec2 unit(Vec2 v) {
  const double l = length(v);
  return l > 0 ? v * (1 / l) : Vec2{};
}

[[noreturn]] void fail(const std::string& file, const std::string& path, const std::string& what) {
  throw InputError(file, path, what);
}

double finite(const json& v, const std::string& file, const std::string& path) {
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    fail(file, path, "expected a finite number");
  return v.get<double>();
}

void write_polyline_path(std::ostream& out, const Polyline& line, bool closed) {
  std::string d = "M";
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (i) d += ' ';
    num(d, line[i].x);
    d += ',';
    num(d, line[i].y);
  }
  if (closed) d += 'Z';
  out << d;
}

// One group of unfilled outlines: every shape's mask curves or barrier curves.
void write_outlines(std::ostream& out, const char* id, const char* colour, const char* width,
                    const Scene& scene, std::vector<Polyline> HatchingShape::*curves, bool closed) {
  out << "<g id=\"" << id << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << width
      << "\">\n";
  for (const HatchingShape& s : scene.shapes)
    for (const Polyline& c : s.*curves) {
      out << "<path d=\"";
      write_polyline_path(out, c, closed);
      out << "\"/>\n";
    }
  out << "</g>\n";
}

}  // namespace

void write_marks_json(std::ostream& out, const std::vector<Mark>& marks) {
  out << "{\"burin\": 1, \"marks\": [";
  for (std::size_t m = 0; m < marks.size(); ++m) {
    // One string per mark: a stream insertion per number cost more than the number itself.
    std::string text = m ? ",\n" : "\n";
    text += "{\"shape\": " + json(marks[m].shape).dump();
    // Only when set: files of marks that do not follow the width keep their bytes.
    if (marks[m].passes_follow_width) text += ", \"passes_follow_width\": true";
    text += ", \"points\": [";
    const auto& pts = marks[m].points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      text += i ? ", [" : "[";
      num(text, pts[i].x);
      text += ", ";
      num(text, pts[i].y);
      text += ", ";
      num(text, pts[i].width);
      text += ']';
    }
    text += "]}";
    out << text;
  }
  out << (marks.empty() ? "" : "\n") << "]}\n";
}

std::vector<Mark> parse_marks_json(const std::string& text, const std::string& file) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    fail(file, "byte " + std::to_string(e.byte), std::string("invalid JSON: ") + e.what());
  }
  if (!doc.is_object() || doc.size() != 2 || !doc.contains("burin") || !doc.contains("marks"))
    fail(file, "/", "expected {\"burin\": 1, \"marks\": [...]}");
  if (doc["burin"] != 1) fail(file, "/burin", "expected the format version 1");
  if (!doc["marks"].is_array()) fail(file, "/marks", "expected an array");
  std::vector<Mark> marks;
  for (std::size_t m = 0; m < doc["marks"].size(); ++m) {
    const json& jm = doc["marks"][m];
    const std::string at = "/marks/" + std::to_string(m);
    const bool has_follow = jm.is_object() && jm.contains("passes_follow_width");
    if (!jm.is_object() || jm.size() != (has_follow ? 3u : 2u) || !jm.contains("shape") ||
        !jm["shape"].is_string() || !jm.contains("points") || !jm["points"].is_array())
      fail(file, at,
           "expected {\"shape\": NAME, \"points\": [[x, y, width], ...]} and optionally "
           "\"passes_follow_width\": true or false");
    Mark mark;
    mark.shape = jm["shape"].get<std::string>();
    if (has_follow) {
      if (!jm["passes_follow_width"].is_boolean())
        fail(file, at + "/passes_follow_width", "expected true or false");
      mark.passes_follow_width = jm["passes_follow_width"].get<bool>();
    }
    for (std::size_t i = 0; i < jm["points"].size(); ++i) {
      const json& p = jm["points"][i];
      const std::string pat = at + "/points/" + std::to_string(i);
      if (!p.is_array() || p.size() != 3) fail(file, pat, "expected [x, y, width]");
      mark.points.push_back({finite(p[0], file, pat + "/0"), finite(p[1], file, pat + "/1"),
                             finite(p[2], file, pat + "/2")});
    }
    marks.push_back(std::move(mark));
  }
  return marks;
}

Polyline mark_outline(const Mark& mark) {
  // Drop repeated spine points: they have no tangent.
  std::vector<MarkPoint> pts;
  for (const MarkPoint& p : mark.points)
    if (pts.empty() || p.x != pts.back().x || p.y != pts.back().y) pts.push_back(p);
  Polyline left, right;
  if (pts.size() < 2) return left;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec2 here{pts[i].x, pts[i].y};
    const Vec2 prev = i > 0 ? Vec2{pts[i - 1].x, pts[i - 1].y} : here;
    const Vec2 next = i + 1 < pts.size() ? Vec2{pts[i + 1].x, pts[i + 1].y} : here;
    // Bisector of the two neighbouring segment directions; at the ends, the one segment's.
    Vec2 t = unit(unit(here - prev) + unit(next - here));
    if (length(t) == 0) t = unit(next - prev);
    const Vec2 n{-t.y, t.x};
    const double half = pts[i].width / 2;
    left.push_back(here + n * half);
    right.push_back(here - n * half);
  }
  left.insert(left.end(), right.rbegin(), right.rend());
  return left;
}

void write_marks_svg(std::ostream& out, const std::vector<Mark>& marks, const Scene& scene,
                     const MarksSvgOptions& options) {
  // One colour per pen so multi-pen drawings read at a glance; pen 1 is black ink.
  static const char* const kPenColours[] = {"#000000", "#c8102e", "#0057b8",
                                            "#00843d", "#ff8200", "#6d2077"};
  const std::string w = num(scene.canvas_width), h = num(scene.canvas_height);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "mm\" height=\"" << h
      << "mm\" viewBox=\"0 0 " << w << " " << h << "\">\n"
      << "<rect width=\"" << w << "\" height=\"" << h << "\" fill=\"#ffffff\"/>\n";
  if (options.show_mask) {
    write_outlines(out, "masks", "#3a7bd5", "0.2", scene, &HatchingShape::mask, true);
    write_outlines(out, "barriers", "#e03c31", "0.3", scene, &HatchingShape::barriers, false);
  }
  auto pen_colour = [&](int pen) -> std::string {
    const auto& listed = options.pen_colours;
    if (listed.empty()) return kPenColours[(std::max(pen, 1) - 1) % 6];
    for (const auto& [number, colour] : listed)
      if (number == pen) return colour;
    return listed.front().second;
  };
  const SvgLayout* layout = options.layout;
  out << "<g id=\"marks\" stroke=\"none\"";
  if (layout)
    out << " data-burin-to-user-units=\"matrix(" << full(layout->a) << "," << full(layout->b) << ","
        << full(layout->c) << "," << full(layout->d) << "," << full(layout->e) << ","
        << full(layout->f) << ")\"";
  out << ">\n";
  int group = -1;  // the shape whose group is open
  for (const Mark& m : marks) {
    const Polyline outline = mark_outline(m);
    if (outline.size() < 3) continue;
    if (layout && m.shape_index != group) {
      if (group >= 0) out << "</g>\n";
      group = m.shape_index;
      const std::size_t i = std::size_t(group);
      out << "<g data-burin-source=\""
          << (i < layout->shape_ids.size() ? xml_escaped(layout->shape_ids[i]) : "") << "\">\n";
    }
    out << "<path fill=\"" << pen_colour(m.pen) << "\" d=\"";
    write_polyline_path(out, outline, true);
    out << "\"/>\n";
  }
  if (group >= 0) out << "</g>\n";
  out << "</g>\n</svg>\n";
}

}  // namespace burin::core
