// The auto-mode walk: every visible element in document order (Inkscape's z-order), with the
// style cascade, transforms, clip paths and <use> clones resolved as Inkscape renders them.
#include "svg_auto_walk.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "burin/base/error.hpp"
#include "burin/core/mask_boolean.hpp"
#include "svg_document.hpp"
#include "svg_lines.hpp"

namespace burin::core::svg {

namespace {

constexpr int kMaxDepth = 100;  // nested groups and clones; deeper is no drawing but an attack

struct Context {
  Style style;
  Affine m;
  bool clipped = false;
  std::vector<Polyline> clip;  // region every descendant is clipped to (when clipped)
  DirectionChoice direction;
};

bool skipped_container(std::string_view n) {
  return n == "defs" || n == "clipPath" || n == "mask" || n == "marker" || n == "pattern" ||
         n == "symbol" || n == "metadata" || n == "title" || n == "desc" || n == "style" ||
         n == "script" || n == "linearGradient" || n == "radialGradient" || n == "filter" ||
         n == "foreignObject" || n.rfind("sodipodi:", 0) == 0 || n.rfind("inkscape:", 0) == 0;
}

Affine transform_of(const pugi::xml_node& el) {
  const pugi::xml_attribute t = el.attribute("transform");
  return t ? parse_transform(t.value()) : Affine{};
}

double area_scale(const Affine& m) {
  return std::sqrt(std::abs(m.a * m.d - m.b * m.c));
}

std::string name_of(const pugi::xml_node& el) {
  const char* label = el.attribute("inkscape:label").value();
  if (*label) return label;
  const char* id = el.attribute("id").value();
  return *id ? std::string(id) : describe(el);
}

// A per-object direction: data-burin-angle, else an "angle=" word of the label.
bool own_direction(const pugi::xml_node& el, DirectionChoice* out) {
  if (const pugi::xml_attribute a = el.attribute("data-burin-angle")) {
    *out = parse_direction(a.value());
    return true;
  }
  std::istringstream words(el.attribute("inkscape:label").value());
  for (std::string w; words >> w;)
    if (w.rfind("angle=", 0) == 0) {
      *out = parse_direction(w.substr(6));
      return true;
    }
  return false;
}

BBox bbox_of(const std::vector<Subpath>& parts) {
  BBox b{1e300, 1e300, -1e300, -1e300};
  for (const Subpath& s : parts)
    for (Vec2 p : s.points)
      b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)};
  return b;
}

class Walker {
 public:
  Walker(const pugi::xml_node& root, double tol, PaintedDrawing& out) : tol_(tol), out_(out) {
    std::vector<pugi::xml_node> todo{root};
    while (!todo.empty()) {
      const pugi::xml_node n = todo.back();
      todo.pop_back();
      if (const char* id = n.attribute("id").value(); *id) ids_.emplace(id, n);
      for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
        if (c.type() == pugi::node_element) todo.push_back(c);
    }
  }

  void children(const pugi::xml_node& parent, const Context& ctx, int depth) {
    if (depth > kMaxDepth)
      throw InputError("", describe(parent), "groups or clones nested deeper than 100 levels");
    for (pugi::xml_node el = parent.first_child(); el; el = el.next_sibling())
      if (el.type() == pugi::node_element) visit(el, ctx, depth);
  }

  std::size_t texts = 0;
  std::string first_text;

 private:
  void visit(const pugi::xml_node& el, const Context& parent, int depth) {
    const std::string_view name = el.name();
    if (skipped_container(name)) return;
    if (name == "g" &&
        (std::string_view(el.attribute("inkscape:label").value()).rfind("#", 0) == 0 ||
         std::string_view(el.attribute("data-burin-role").value()) == "marks"))
      return;  // a layer kept out of plots, or burin's own marks layer
    try {
      Context c = parent;
      c.style = cascade(parent.style, el);
      if (!c.style.display || !(c.style.opacity > 0)) return;
      c.m = parent.m * transform_of(el);
      own_direction(el, &c.direction);
      if (!c.style.clip_path.empty() && !apply_clip(c)) return;  // clipped away entirely
      if (el.attribute("mask") && !warned_mask_) {
        out_.warnings.push_back(describe(el) +
                                ": its SVG mask (soft transparency) is ignored; drawn unmasked");
        warned_mask_ = true;
      }
      if (name == "g" || name == "a" || name == "switch") {
        children(el, c, depth + 1);
      } else if (name == "use") {
        clone(el, c, depth);
      } else if (name == "text" || name == "flowRoot") {
        if (texts++ == 0) first_text = describe(el);
      } else if (name == "image") {
        if (!warned_image_)
          out_.warnings.push_back(describe(el) +
                                  ": an image is not drawn (only paths, shapes "
                                  "and their fills and strokes are)");
        warned_image_ = true;
      } else if (is_geometry(name) && c.style.visible) {
        geometry(el, c);
      }
    } catch (const SvgSyntaxError& e) {
      throw InputError("", describe(el), e.what());
    }
  }

  void clone(const pugi::xml_node& use, Context& c, int depth) {
    std::string href = use.attribute("xlink:href").value();
    if (href.empty()) href = use.attribute("href").value();
    const auto it = ids_.find(url_id(href));
    if (it == ids_.end())
      throw SvgSyntaxError("clone (<use>) of \"" + href + "\", which is not in the document");
    auto len = [&](const char* n) {
      const char* v = use.attribute(n).value();
      return *v ? parse_length(v) : 0.0;
    };
    c.m = c.m * Affine{1, 0, 0, 1, len("x"), len("y")};
    const pugi::xml_node target = it->second;
    if (std::string_view(target.name()) == "symbol")
      children(target, c, depth + 1);
    else
      visit(target, c, depth + 1);
  }

  // The clip path's region in mm, intersected with the clip already in force; false when
  // nothing is left.
  bool apply_clip(Context& c) {
    const auto it = ids_.find(c.style.clip_path);
    if (it == ids_.end() || std::string_view(it->second.name()) != "clipPath")
      throw SvgSyntaxError("clip-path refers to \"#" + c.style.clip_path +
                           "\", which is no <clipPath> of the document");
    const pugi::xml_node cp = it->second;
    if (std::string_view(cp.attribute("clipPathUnits").value()) == "objectBoundingBox")
      throw SvgSyntaxError("clip path \"" + c.style.clip_path +
                           "\" uses clipPathUnits=\"objectBoundingBox\"; set it in user space "
                           "(Object > Clip > Release, then Set Clip again in Inkscape)");
    const Affine m = c.m * transform_of(cp);
    PaintedRegion region;
    Style clip_style = cascade(Style{}, cp);
    for (pugi::xml_node k = cp.first_child(); k; k = k.next_sibling()) {
      if (k.type() != pugi::node_element) continue;
      pugi::xml_node shape = k;
      Affine km = m * transform_of(k);
      if (std::string_view(k.name()) == "use") {
        std::string href = k.attribute("xlink:href").value();
        if (href.empty()) href = k.attribute("href").value();
        const auto t = ids_.find(url_id(href));
        if (t == ids_.end()) continue;
        shape = t->second;
        km = km * transform_of(shape);
      }
      if (!is_geometry(shape.name())) continue;
      const Style ks = cascade(clip_style, k);
      if (!ks.display) continue;
      region.paint(fill_of(shape, km, ks.clip_evenodd), 0);
    }
    std::vector<Polyline> curves = region.outline();
    if (c.clipped) curves = curves.empty() ? curves : mask_intersection(c.clip, curves);
    c.clipped = true;
    c.clip = std::move(curves);
    return !c.clip.empty();
  }

  std::vector<Polyline> fill_of(const pugi::xml_node& el, const Affine& m, bool evenodd) {
    std::vector<Polyline> loops;
    for (Subpath& s : element_subpaths(el, m, tol_)) loops.push_back(std::move(s.points));
    try {
      return fill_region(loops, evenodd ? FillRule::evenodd : FillRule::nonzero);
    } catch (const std::invalid_argument& e) {
      throw SvgSyntaxError(std::string("its outline ") + e.what() +
                           "; Path > Union in Inkscape splits it into outlines that do not");
    }
  }

  void geometry(const pugi::xml_node& el, const Context& c) {
    const Style& s = c.style;
    if (s.fill.kind != Paint::none && s.fill_opacity * s.opacity > 0) {
      std::vector<Polyline> region = fill_of(el, c.m, s.fill_evenodd);
      if (c.clipped && !region.empty()) region = mask_intersection(region, c.clip);
      if (!region.empty()) {
        PaintedFill f{name_of(el), describe(el), std::move(region),
                      paint_of(el, c, s.fill, s.fill_opacity), c.direction};
        out_.order.push_back({true, out_.fills.size()});
        out_.fills.push_back(std::move(f));
      }
    }
    if (s.stroke.kind != Paint::none && s.stroke_opacity * s.opacity > 0 && s.stroke_width > 0) {
      const double scale = area_scale(c.m);
      std::vector<double> dashes = s.dasharray;
      for (double& d : dashes) d *= scale;
      PaintedStroke st;
      st.name = name_of(el);
      st.where = describe(el);
      st.width = s.stroke_width * scale;
      const PaintField paint = paint_of(el, c, s.stroke, s.stroke_opacity);
      st.colour = paint.darkest();
      paint.colour_at({0, 0}, &st.opacity);
      for (Subpath& part : element_subpaths(el, c.m, tol_)) {
        if (part.closed && part.points.size() > 2) part.points.push_back(part.points.front());
        for (Polyline& dash : dash_line(part.points, dashes, s.dashoffset * scale)) {
          if (!c.clipped) {
            st.lines.push_back(std::move(dash));
            continue;
          }
          for (Polyline& piece : cut_line(dash, c.clip, true)) st.lines.push_back(std::move(piece));
        }
      }
      if (!st.lines.empty()) {
        out_.order.push_back({false, out_.strokes.size()});
        out_.strokes.push_back(std::move(st));
      }
    }
  }

  PaintField paint_of(const pugi::xml_node& el, const Context& c, const Paint& p,
                      double own_opacity) {
    const double opacity = own_opacity * c.style.opacity;
    if (p.kind == Paint::colour) return PaintField(p.rgb, opacity);
    const auto it = ids_.find(p.server_id);
    const std::string_view kind = it == ids_.end() ? "" : it->second.name();
    if (kind == "linearGradient" || kind == "radialGradient")
      return PaintField(it->second, ids_, c.m, bbox_of(element_subpaths(el, Affine{}, tol_)),
                        opacity);
    out_.warnings.push_back(describe(el) + ": paint \"url(#" + p.server_id +
                            ")\" is no gradient of the document; drawn as mid grey");
    return PaintField(Rgb{0.5, 0.5, 0.5}, opacity);
  }

  double tol_;
  PaintedDrawing& out_;
  std::unordered_map<std::string, pugi::xml_node> ids_;
  bool warned_image_ = false, warned_mask_ = false;
};

}  // namespace

DirectionChoice parse_direction(const std::string& text) {
  DirectionChoice d;
  if (text == "outline") {
    d.mode = DirectionChoice::outline;
  } else if (text == "long-axis") {
    d.mode = DirectionChoice::long_axis;
  } else {
    char* end = nullptr;
    d.degrees = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(d.degrees))
      throw SvgSyntaxError("angle: expected degrees, outline or long-axis, got \"" + text + "\"");
  }
  return d;
}

PaintedDrawing read_painted(const pugi::xml_node& root, const Affine& to_mm, double tolerance,
                            DirectionChoice document_direction, const std::string& file) {
  PaintedDrawing out;
  Walker w(root, tolerance, out);
  Context c;
  c.m = to_mm;
  c.direction = document_direction;
  try {
    c.style = cascade(Style{}, root);
    w.children(root, c, 0);
  } catch (const SvgSyntaxError& e) {
    throw InputError(file, "<svg>", e.what());
  } catch (const InputError& e) {
    if (e.file() == file) throw;
    throw InputError(file, e.place(), std::string(e.what()).substr(e.place().size() + 2));
  }
  if (w.texts > 0)
    throw InputError(file, w.first_text,
                     w.texts == 1 ? "is still text; burin draws outlines: select it and use "
                                    "Path > Object to Path in Inkscape, then save"
                                  : "and " + std::to_string(w.texts - 1) +
                                        " more text objects are still text; burin draws "
                                        "outlines: select all (Edit > Select All in All "
                                        "Layers) and use Path > Object to Path, then save");
  return out;
}

}  // namespace burin::core::svg
