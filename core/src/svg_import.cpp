// Inkscape drawings to scenes (docs/inkscape.md): each top-level layer or group is a hatching
// shape; its paths are mask curves, barriers, multi-dir guides or source strokes by their label,
// class or id; the result is scene JSON version 1, validated by the scene loader with errors
// mapped back to the SVG elements they came from.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <sstream>

#include "burin/base/error.hpp"
#include "burin/base/number_format.hpp"
#include "burin/base/text_file.hpp"
#include "burin/core/svg_import.hpp"
#include "scene_json_detail.hpp"
#include "svg_document.hpp"
#include "svg_shape_params.hpp"

namespace burin::core {

namespace {

using nlohmann::json;
using svg::Affine;
using svg::SvgSyntaxError;

enum class Role { none, mask, barrier, guide, source };
constexpr const char* kRoleNames[] = {"", "mask", "barrier", "guide", "source"};

bool starts_with_word(std::string text, std::string_view role) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text.rfind(role, 0) == 0;
}

// Label first (what Inkscape's Layers and Objects panel shows), then class words, then id.
Role role_of(const pugi::xml_node& el) {
  for (int r = 1; r <= 4; ++r)
    if (starts_with_word(el.attribute("inkscape:label").value(), kRoleNames[r])) return Role(r);
  std::istringstream classes(el.attribute("class").value());
  for (std::string word; classes >> word;)
    for (int r = 1; r <= 4; ++r)
      if (word == kRoleNames[r] || word == "burin-" + std::string(kRoleNames[r])) return Role(r);
  for (int r = 1; r <= 4; ++r)
    if (starts_with_word(el.attribute("id").value(), kRoleNames[r])) return Role(r);
  return Role::none;
}

Affine transform_of(const pugi::xml_node& el) {
  const pugi::xml_attribute t = el.attribute("transform");
  return t ? svg::parse_transform(t.value()) : Affine{};
}

std::string point_text(Vec2 p) {
  return "(" + format_short(p.x) + ", " + format_short(p.y) + ") mm";
}

double rounded(double v) {
  return std::round(v * 1e5) / 1e5;
}  // 10 nm: far below tolerance

json points_json(const Polyline& line) {
  json out = json::array();
  for (Vec2 p : line) out.push_back(json::array({rounded(p.x), rounded(p.y)}));
  return out;
}

// Where a piece of the scene JSON came from, for error messages.
struct Origin {
  std::string pointer;  // "/shapes/0/mask/2"
  std::string place;    // "element \"mask1\", subpath 1"
};

// An <image> in a shape's layer: its tone target (docs/tone.md), on its rectangle in mm.
struct ToneImage {
  std::string href;  // file path (relative to the SVG) or data: URI
  BBox rect;
  std::string place;
};

// What a barrier does, from the words after "barrier" in its (or its group's) label
// (docs/inkscape.md): "width", "spacing", "direction" name the fields it splits (it then lets
// marks through), "stops" keeps it stopping them, "taper=3" tapers the marks ending on it
// over 3 mm. Other words are a name. Null: the paper's barrier.
json barrier_role_keys(const std::string& label) {
  std::string text = label;
  for (char& c : text) c = c == ',' ? ' ' : char(std::tolower(static_cast<unsigned char>(c)));
  std::istringstream in(text);
  std::string word;
  in >> word;  // "barrier..."
  json splits = json::array(), keys = json::object();
  while (in >> word) {
    if (word == "width" || word == "spacing" || word == "direction") {
      splits.push_back(word);
    } else if (word == "stops") {
      keys["stops"] = true;
    } else if (word.rfind("taper=", 0) == 0) {
      char* end = nullptr;
      const double mm = std::strtod(word.c_str() + 6, &end);
      if (end == word.c_str() + 6 || *end != '\0')
        throw SvgSyntaxError("label \"" + label + "\": expected a length in mm after taper=");
      keys["taper"] = mm;
    }
  }
  if (!splits.empty()) keys["splits"] = std::move(splits);
  return keys.empty() ? json() : keys;
}

struct Collected {
  std::vector<ToneImage> images;
  std::vector<Polyline> curves[5];
  std::vector<std::string> places[5];       // origin of each curve
  std::vector<std::string> barrier_labels;  // per barrier curve: the label that made it one
  std::vector<double> source_widths;        // data-burin-width of each source stroke (NaN if none)
};

class ShapeWalker {
 public:
  ShapeWalker(double tolerance, Collected& out) : tol_(tolerance), out_(out) {}

  void walk(const pugi::xml_node& group, const Affine& m, Role inherited, int depth = 0,
            const std::string& inherited_label = "") {
    constexpr int kMaxDepth = 100;  // nested groups; deeper is no drawing but an attack
    if (depth > kMaxDepth)
      throw InputError("", svg::describe(group), "groups nested deeper than 100 levels");
    for (pugi::xml_node el = group.first_child(); el; el = el.next_sibling()) {
      if (el.type() != pugi::node_element || svg::is_hidden(el)) continue;
      const std::string_view name = el.name();
      try {
        const Role own = role_of(el);
        const Role role = own != Role::none ? own : inherited;
        // The words of a barrier's label (one that starts with "barrier") say what it does.
        const char* own_label = el.attribute("inkscape:label").value();
        const std::string label = own == Role::none ? inherited_label
                                  : own == Role::barrier && starts_with_word(own_label, "barrier")
                                      ? own_label
                                      : "";
        if (name == "g" || name == "a" || name == "switch") {
          walk(el, m * transform_of(el), role, depth + 1, label);
        } else if (svg::is_geometry(name)) {
          add(el, m * transform_of(el), role, label);
        } else if (name == "image") {
          add_image(el, m * transform_of(el));
        } else if (name == "use") {
          throw SvgSyntaxError(
              "clones (<use>) are not supported; unlink the clone first (Edit > Clone > Unlink "
              "Clone)");
        }  // text, titles and the like carry no geometry for hatching
      } catch (const SvgSyntaxError& e) {
        throw InputError("", svg::describe(el), e.what());
      }
    }
  }

 private:
  void add_image(const pugi::xml_node& el, const Affine& m) {
    std::string href = el.attribute("xlink:href").value();
    if (href.empty()) href = el.attribute("href").value();
    if (href.rfind("file://", 0) == 0) href = href.substr(7);
    if (href.empty()) throw SvgSyntaxError("is an image without an href (link or embedded data)");
    if (std::abs(m.b) > 1e-9 || std::abs(m.c) > 1e-9)
      throw SvgSyntaxError("is rotated or skewed; a tone target image must stay axis-aligned");
    const double x = svg::parse_length(el.attribute("x").value());
    const double y = svg::parse_length(el.attribute("y").value());
    const double w = svg::parse_length(el.attribute("width").value());
    const double h = svg::parse_length(el.attribute("height").value());
    const Vec2 a = m.apply({x, y}), b = m.apply({x + w, y + h});
    const BBox rect{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
    if (!(rect.width() > 0 && rect.height() > 0))
      throw SvgSyntaxError("is an image without width and height");
    out_.images.push_back({href, rect, svg::describe(el)});
  }

  void add(const pugi::xml_node& el, const Affine& m, Role role, const std::string& label) {
    if (role == Role::none)
      throw SvgSyntaxError(
          "not marked as mask, barrier, guide or source: start its label "
          "(Object Properties), id or class with one of these words, or hide it");
    const std::vector<svg::Subpath> parts = svg::element_subpaths(el, m, tol_);
    if (parts.empty()) throw SvgSyntaxError("has no drawable outline");
    const std::size_t r = std::size_t(role);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const Polyline& line = parts[k].points;
      if (role == Role::mask && !parts[k].closed && line.size() > 1 &&
          length(line.back() - line.front()) > tol_)
        throw SvgSyntaxError(
            std::string("is a mask but ") +
            (parts.size() > 1 ? "its subpath " + std::to_string(k + 1) : "it") +
            " is open: it ends at " + point_text(line.back()) + ", not at its start " +
            point_text(line.front()) +
            "; close it (Node tool: select both end nodes, Shift+J) or label it barrier");
      out_.curves[r].push_back(parts[k].points);
      out_.places[r].push_back(svg::describe(el) +
                               (parts.size() > 1 ? ", subpath " + std::to_string(k + 1) : ""));
      if (role == Role::barrier) out_.barrier_labels.push_back(label);
      if (role == Role::source) {
        const char* w = el.attribute("data-burin-width").value();
        out_.source_widths.push_back(*w ? std::strtod(w, nullptr) : std::nan(""));
      }
    }
  }
  double tol_;
  Collected& out_;
};

struct Built {
  json scene;
  std::vector<Origin> origins;
  svg::Affine to_mm;
  std::vector<std::string> shape_ids;
};

void add_curves(json& shape, const char* key, const Collected& c, Role role,
                std::size_t shape_index, std::vector<Origin>& origins) {
  const std::size_t r = std::size_t(role);
  if (c.curves[r].empty()) return;
  json lines = json::array();
  for (std::size_t k = 0; k < c.curves[r].size(); ++k) {
    origins.push_back(
        {"/shapes/" + std::to_string(shape_index) + "/" + key + "/" + std::to_string(k),
         c.places[r][k]});
    json line = points_json(c.curves[r][k]);
    if (role == Role::barrier)
      if (json keys = barrier_role_keys(c.barrier_labels[k]); !keys.is_null()) {
        keys["curve"] = std::move(line);
        line = std::move(keys);
      }
    lines.push_back(std::move(line));
  }
  shape[key] = std::move(lines);
}

json shape_json(const pugi::xml_node& layer, const Affine& m, std::size_t index, double tol,
                std::vector<Origin>& origins) {
  const svg::ShapeParams params = svg::shape_params(layer, int(index));
  const std::string where = "layer \"" + params.name + "\" (" + svg::describe(layer) + ")";
  origins.push_back({"/shapes/" + std::to_string(index), where});
  Collected c;
  ShapeWalker(tol, c).walk(layer, m,
                           Role::none);  // the layer is the shape; a label "masked torso" is a name
  json shape = json::object();
  shape["name"] = params.name;
  shape.update(params.keys);
  add_curves(shape, "mask", c, Role::mask, index, origins);
  add_curves(shape, "barriers", c, Role::barrier, index, origins);
  const auto& sources = c.curves[std::size_t(Role::source)];
  const auto& guides = c.curves[std::size_t(Role::guide)];
  json ops = json::array();
  if (!sources.empty()) {
    if (sources.size() != 2)
      throw SvgSyntaxError("needs exactly two source strokes to create the shape from, got " +
                           std::to_string(sources.size()));
    if (shape.contains("mask"))
      throw SvgSyntaxError(
          "has both source strokes and mask paths; a shape created from source "
          "strokes takes its mask from them, so remove one or the other");
    json op = {{"op", "create_from_strokes"},
               {"strokes", json::array({points_json(sources[0]), points_json(sources[1])})}};
    if (!std::isnan(c.source_widths[0]) && !std::isnan(c.source_widths[1]))
      op["widths"] = json::array({c.source_widths[0], c.source_widths[1]});
    ops.push_back(std::move(op));
  } else if (!shape.contains("mask") && c.images.size() == 1) {
    // A layer holding just a picture: the picture's rectangle is the mask.
    const BBox& r = c.images.front().rect;
    shape["mask"] =
        json::array({points_json({{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}})});
  } else if (!shape.contains("mask")) {
    throw SvgSyntaxError(
        "has no mask: label a closed path \"mask\" (or draw two \"source\" strokes)");
  }
  if (!guides.empty()) {
    json g = json::array();
    for (const Polyline& line : guides) g.push_back(points_json(line));
    ops.push_back({{"op", "multi_dir"}, {"guides", std::move(g)}});
  }
  if (c.images.size() > 1)
    throw SvgSyntaxError("holds " + std::to_string(c.images.size()) +
                         " images; a hatching layer takes one tone target image (" +
                         c.images[1].place + " is the second)");
  if (!c.images.empty()) {
    const ToneImage& im = c.images.front();
    json tone = {{"op", "tone"},
                 {"image", im.href},
                 {"rect", json::array({json::array({rounded(im.rect.x0), rounded(im.rect.y0)}),
                                       json::array({rounded(im.rect.x1), rounded(im.rect.y1)})})}};
    origins.push_back(
        {"/shapes/" + std::to_string(index) + "/ops/" + std::to_string(ops.size()), im.place});
    ops.push_back(std::move(tone));
  }
  if (!ops.empty()) shape["ops"] = std::move(ops);
  return shape;
}

bool is_layer(const pugi::xml_node& el) {
  return std::string_view(el.name()) == "g" &&
         std::string_view(el.attribute("inkscape:groupmode").value()) == "layer";
}

// A layer holding Inkscape sub-layers is a folder of shapes, not a shape itself.
bool is_folder(const pugi::xml_node& el) {
  if (!is_layer(el)) return false;
  for (pugi::xml_node child = el.first_child(); child; child = child.next_sibling())
    if (child.type() == pugi::node_element && !svg::is_hidden(child) && is_layer(child))
      return true;
  return false;
}

// Scene-wide keys on the root element (docs/inkscape.md, "Occlusion").
void add_document_keys(const pugi::xml_node& root, Built& b, const std::string& file) {
  try {
    const json keys = svg::document_params(root);
    for (const auto& [key, value] : keys.items()) {
      b.scene[key] = value;
      b.origins.push_back({"/" + key, "<svg> attribute data-burin-" + key});
    }
  } catch (const SvgSyntaxError& e) {
    throw InputError(file, "<svg>", e.what());
  }
}

// The shapes of `parent`'s layers in document order, which is Inkscape's z-order (bottom
// first); a folder layer's sub-layers take its place in that order.
void add_layers(const pugi::xml_node& parent, const Affine& m, int depth, double tolerance,
                Built& b, const std::string& file) {
  constexpr int kMaxDepth = 100;  // nested folders; deeper is no drawing but an attack
  if (depth > kMaxDepth)
    throw InputError(file, svg::describe(parent), "layers nested deeper than 100 levels");
  for (pugi::xml_node el = parent.first_child(); el; el = el.next_sibling()) {
    if (el.type() != pugi::node_element || svg::is_hidden(el)) continue;
    const std::string_view name = el.name();
    try {
      if (name == "g") {
        if (starts_with_word(el.attribute("inkscape:label").value(), "#")) continue;
        // burin's own output (the Inkscape extension's "burin marks" layer) is never an input.
        if (std::string_view(el.attribute("data-burin-role").value()) == "marks") continue;
        if (depth > 0 && !is_layer(el))
          throw SvgSyntaxError(
              "is a group beside sub-layers; move it into the sub-layer of its hatching shape");
        if (is_folder(el)) {
          if (svg::has_shape_params(el))
            throw SvgSyntaxError(
                "holds sub-layers, so it is no hatching shape: set shape parameters on its "
                "sub-layers");
          add_layers(el, m * transform_of(el), depth + 1, tolerance, b, file);
          continue;
        }
        const std::size_t index = b.scene["shapes"].size();
        b.scene["shapes"].push_back(
            shape_json(el, m * transform_of(el), index, tolerance, b.origins));
        b.shape_ids.emplace_back(el.attribute("id").value());
      } else if (svg::is_geometry(name) || name == "use") {
        throw SvgSyntaxError(depth == 0 ? "is outside any layer; move it into the layer of its "
                                          "hatching shape"
                                        : "is beside sub-layers; move it into the sub-layer of "
                                          "its hatching shape");
      }
    } catch (const SvgSyntaxError& e) {
      throw InputError(file, svg::describe(el), e.what());
    } catch (const InputError& e) {
      if (e.file() == file) throw;
      throw InputError(file, e.place(), std::string(e.what()).substr(e.place().size() + 2));
    }
  }
}

std::string line_column(const std::string& text, std::ptrdiff_t offset) {
  std::size_t line = 1, column = 1;
  for (std::ptrdiff_t i = 0; i < offset && std::size_t(i) < text.size(); ++i) {
    column = text[std::size_t(i)] == '\n' ? 1 : column + 1;
    line += text[std::size_t(i)] == '\n';
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

Built build(const std::string& text, const std::string& file, const SvgImportOptions& options) {
  if (!(options.tolerance > 0)) throw InputError(file, "", "flattening tolerance must be positive");
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed)
    throw InputError(file, line_column(text, parsed.offset),
                     std::string("invalid XML: ") + parsed.description());
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "svg")
    throw InputError(file, "",
                     "not an SVG document (root element <" + std::string(root.name()) + ">)");
  Built b;
  svg::Frame frame;
  try {
    frame = svg::document_frame(root);
  } catch (const SvgSyntaxError& e) {
    throw InputError(file, "<svg>", e.what());
  }
  b.scene = {{"burin", 1},
             {"canvas", {{"width", rounded(frame.width_mm)}, {"height", rounded(frame.height_mm)}}},
             {"shapes", json::array()}};
  b.to_mm = frame.to_mm;
  add_document_keys(root, b, file);
  add_layers(root, frame.to_mm, 0, options.tolerance, b, file);
  if (b.scene["shapes"].empty())
    throw InputError(file, "",
                     "no hatching shapes: draw each shape in its own layer (docs/inkscape.md), or "
                     "hatch and plot the drawing as it is painted (burin plot FILE --auto)");
  return b;
}

// The loader's error, re-placed at the SVG element the offending JSON came from.
[[noreturn]] void rethrow_at_origin(const InputError& e, const std::vector<Origin>& origins) {
  std::string what = e.what();
  const std::string prefix = e.file() + ": " + e.place() + ": ";
  if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
  const Origin* best = nullptr;
  for (const Origin& o : origins) {
    const std::string& p = e.place();
    if (p.rfind(o.pointer, 0) == 0 &&
        (p.size() == o.pointer.size() || p[o.pointer.size()] == '/') &&
        (!best || o.pointer.size() > best->pointer.size()))
      best = &o;
  }
  if (!best) throw e;
  // "mask curve 3" of the scene is some element of the drawing: name it as the user does.
  const std::size_t mask_at = best->pointer.find("/mask/");
  if (mask_at != std::string::npos) {
    const std::string curves = best->pointer.substr(0, mask_at) + "/mask/";
    static const std::regex numbered("mask curve (\\d+)");
    std::string named;
    std::sregex_iterator it(what.begin(), what.end(), numbered), end;
    std::size_t from = 0;
    for (; it != end; ++it) {
      const std::string pointer = curves + (*it)[1].str();
      const auto o = std::find_if(origins.begin(), origins.end(),
                                  [&](const Origin& x) { return x.pointer == pointer; });
      if (o == origins.end()) continue;
      named += what.substr(from, std::size_t(it->position()) - from) + "mask " + o->place;
      from = std::size_t(it->position() + it->length());
    }
    what = named + what.substr(from);
  }
  const std::string rest = e.place().substr(best->pointer.size());
  throw InputError(e.file(), best->place, (rest.empty() ? "" : rest.substr(1) + ": ") + what);
}

Scene to_scene(const Built& b, const std::string& file) {
  try {
    const std::size_t slash = file.find_last_of('/');
    return scene_json::scene_from_json(
        b.scene, file, slash == std::string::npos ? "." : file.substr(0, slash + 1));
  } catch (const InputError& e) {
    rethrow_at_origin(e, b.origins);
  }
}

}  // namespace

json svg_to_scene_json(const std::string& text, const std::string& source,
                       const SvgImportOptions& o) {
  Built b = build(text, source, o);
  to_scene(b, source);  // validate now, so a bad drawing never becomes a scene file
  return std::move(b.scene);
}

json import_svg_json(const std::string& path, const SvgImportOptions& o) {
  return svg_to_scene_json(read_text_file(path), path, o);
}

Scene parse_svg_scene(const std::string& text, const std::string& source,
                      const SvgImportOptions& o) {
  if (o.mode == SvgMode::automatic || (o.mode == SvgMode::detect && !svg_uses_layers(text)))
    return parse_svg_auto(text, source, o);
  return to_scene(build(text, source, o), source);
}

SvgLayout svg_layout(const std::string& text, const std::string& source,
                     const SvgImportOptions& o) {
  const Built b = build(text, source, o);
  SvgLayout out = svg::layout_to_user_units(b.to_mm, source);
  out.shape_ids = b.shape_ids;
  return out;
}

Scene import_svg_scene(const std::string& path) {
  return parse_svg_scene(read_text_file(path), path);
}

Scene import_svg_scene(const std::string& path, const SvgImportOptions& o) {
  return parse_svg_scene(read_text_file(path), path, o);
}

namespace {

// A layer (or group) whose visible content is one or more <image>s and nothing else: in
// burin's convention the image is the layer's tone target (docs/tone.md), not a drawing's photo.
bool holds_only_images(const pugi::xml_node& group) {
  bool image = false;
  for (pugi::xml_node c = group.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element || svg::is_hidden(c)) continue;
    if (std::string_view(c.name()) != "image") return false;
    image = true;
  }
  return image;
}

}  // namespace

bool svg_uses_layers(const std::string& text) {
  pugi::xml_document doc;
  if (!doc.load_buffer(text.data(), text.size())) return true;  // the layer reader says why
  std::vector<pugi::xml_node> todo{doc.document_element()};
  for (std::size_t visited = 0; !todo.empty() && visited < 10000000; ++visited) {
    const pugi::xml_node el = todo.back();
    todo.pop_back();
    for (pugi::xml_node c = el.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element || svg::is_hidden(c)) continue;
      const std::string_view name = c.name();
      if (name == "defs" || name == "clipPath" || name == "mask" || name == "symbol" ||
          name == "marker" || name == "pattern" || name == "metadata")
        continue;
      if (std::string_view(c.attribute("data-burin-role").value()) == "marks") continue;
      if ((svg::is_geometry(name) || name == "use") && role_of(c) != Role::none) return true;
      if (name == "g" && holds_only_images(c)) return true;  // a picture's layer: its tone target
      if (name == "g" || name == "a" || name == "switch") todo.push_back(c);
    }
  }
  return false;
}

}  // namespace burin::core
