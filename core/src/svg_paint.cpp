// Gradient paint servers: stops, gradientUnits, gradientTransform and xlink:href chains, read
// once per filled element and sampled at the cells of its hatching shape's grid.
#include "svg_paint.hpp"

#include <algorithm>
#include <cmath>

namespace burin::core::svg {

namespace {

double attr_number(const pugi::xml_node& el, const char* name, double fallback, bool bbox_units) {
  const pugi::xml_attribute a = el.attribute(name);
  if (!a) return fallback;
  std::string v = a.value();
  if (!v.empty() && v.back() == '%') return std::strtod(v.c_str(), nullptr) / 100;
  try {
    return bbox_units ? parse_number_list(v).at(0) : parse_length(v);
  } catch (const std::exception&) {
    throw SvgSyntaxError(std::string("gradient attribute ") + name + ": expected a number, got \"" +
                         v + "\"");
  }
}

// The gradient and the gradients it refers to by href, nearest first (cycles cut).
std::vector<pugi::xml_node> chain(const pugi::xml_node& g,
                                  const std::unordered_map<std::string, pugi::xml_node>& ids) {
  std::vector<pugi::xml_node> out{g};
  while (out.size() < 32) {
    const pugi::xml_node& last = out.back();
    std::string href = last.attribute("xlink:href").value();
    if (href.empty()) href = last.attribute("href").value();
    const auto it = ids.find(url_id(href));
    if (it == ids.end() || std::find(out.begin(), out.end(), it->second) != out.end()) break;
    out.push_back(it->second);
  }
  return out;
}

// The first node of the chain that has attribute `name` (gradients inherit through href).
pugi::xml_node holder(const std::vector<pugi::xml_node>& c, const char* name) {
  for (const pugi::xml_node& n : c)
    if (n.attribute(name)) return n;
  return c.front();
}

std::vector<GradientStop> stops_of(const std::vector<pugi::xml_node>& c) {
  for (const pugi::xml_node& g : c) {
    std::vector<GradientStop> stops;
    for (pugi::xml_node s = g.child("stop"); s; s = s.next_sibling("stop")) {
      GradientStop st;
      std::string off = s.attribute("offset").value();
      st.offset = std::strtod(off.c_str(), nullptr) / (!off.empty() && off.back() == '%' ? 100 : 1);
      st.offset = std::clamp(st.offset, stops.empty() ? 0.0 : stops.back().offset, 1.0);
      std::string colour = s.attribute("stop-color").value(),
                  opacity = s.attribute("stop-opacity").value();
      const std::string style = s.attribute("style").value();
      for (const char* key : {"stop-color:", "stop-opacity:"}) {
        const std::size_t at = style.find(key);
        if (at == std::string::npos) continue;
        const std::size_t from = at + std::string_view(key).size();
        const std::string value = style.substr(from, style.find(';', from) - from);
        (key[5] == 'c' ? colour : opacity) = value;
      }
      st.rgb = parse_colour(colour.empty() ? "black" : colour);
      st.opacity =
          opacity.empty() ? 1 : std::clamp(std::strtod(opacity.c_str(), nullptr), 0.0, 1.0);
      stops.push_back(st);
    }
    if (!stops.empty()) return stops;
  }
  return {};
}

}  // namespace

Affine inverse(const Affine& m) {
  const double det = m.a * m.d - m.b * m.c;
  if (!(std::abs(det) > 1e-300)) throw SvgSyntaxError("a transform is singular (scale 0)");
  const double ia = m.d / det, ib = -m.b / det, ic = -m.c / det, id = m.a / det;
  return {ia, ib, ic, id, -(ia * m.e + ic * m.f), -(ib * m.e + id * m.f)};
}

PaintField::PaintField(const Rgb& flat_colour, double opacity)
    : stops_{{0, flat_colour, 1}}, opacity_(opacity) {}

PaintField::PaintField(const pugi::xml_node& g,
                       const std::unordered_map<std::string, pugi::xml_node>& ids,
                       const Affine& to_mm, const BBox& box, double opacity)
    : opacity_(opacity) {
  const std::vector<pugi::xml_node> c = chain(g, ids);
  stops_ = stops_of(c);
  if (stops_.empty()) {  // SVG 1.1 13.2.4: no stops paints nothing
    stops_ = {{0, {1, 1, 1}, 0}};
    return;
  }
  const bool bbox_units =
      std::string_view(holder(c, "gradientUnits").attribute("gradientUnits").value()) !=
      "userSpaceOnUse";
  Affine frame = to_mm;
  if (bbox_units)
    frame = frame *
            Affine{std::max(box.width(), 1e-9), 0, 0, std::max(box.height(), 1e-9), box.x0, box.y0};
  if (const char* t = holder(c, "gradientTransform").attribute("gradientTransform").value(); *t)
    frame = frame * parse_transform(t);
  from_mm_ = inverse(frame);
  auto num = [&](const char* name, double fallback) {
    return attr_number(holder(c, name), name, fallback, bbox_units);
  };
  if (std::string_view(g.name()) == "radialGradient") {
    kind_ = radial;
    p1_ = {num("cx", 0.5), num("cy", 0.5)};
    p2_ = {num("r", 0.5), 0};
  } else {
    kind_ = linear;
    p1_ = {num("x1", 0), num("y1", 0)};
    p2_ = {num("x2", 1), num("y2", 0)};
  }
  if (stops_.size() == 1) kind_ = flat;
}

Rgb PaintField::colour_at(Vec2 p, double* opacity) const {
  double t = 0;
  if (kind_ != flat) {
    const Vec2 q = {from_mm_.a * p.x + from_mm_.c * p.y + from_mm_.e,
                    from_mm_.b * p.x + from_mm_.d * p.y + from_mm_.f};
    if (kind_ == linear) {
      const Vec2 d = p2_ - p1_;
      const double len2 = dot(d, d);
      t = len2 > 0 ? dot(q - p1_, d) / len2 : 1;
    } else {
      t = p2_.x > 0 ? distance(q, p1_) / p2_.x : 1;
    }
    t = std::clamp(t, 0.0, 1.0);  // spreadMethod pad
  }
  std::size_t k = 0;
  while (k + 1 < stops_.size() && stops_[k + 1].offset < t) ++k;
  const GradientStop& a = stops_[k];
  const GradientStop& b = stops_[std::min(k + 1, stops_.size() - 1)];
  const double span = b.offset - a.offset;
  const double u = span > 0 ? std::clamp((t - a.offset) / span, 0.0, 1.0) : (t > a.offset ? 1 : 0);
  // Premultiplied interpolation, as Cairo (Inkscape's renderer) mixes stops.
  const double oa = a.opacity, ob = b.opacity, o = oa + u * (ob - oa);
  *opacity = o * opacity_;
  if (!(o > 0)) return {1, 1, 1};
  auto mixc = [&](double ca, double cb) { return (ca * oa + u * (cb * ob - ca * oa)) / o; };
  return {mixc(a.rgb.r, b.rgb.r), mixc(a.rgb.g, b.rgb.g), mixc(a.rgb.b, b.rgb.b)};
}

Rgb PaintField::darkest() const {
  const GradientStop* best = &stops_.front();
  for (const GradientStop& s : stops_)
    if (darkness(s.rgb) * s.opacity > darkness(best->rgb) * best->opacity) best = &s;
  return best->rgb;
}

}  // namespace burin::core::svg
