// Auto mode (docs/any-drawing.md): a drawing as painted becomes a scene. Each filled object is
// a hatching shape whose fields reach its fill's tone with the pen its colour maps to (the
// coverage model of burin/core/tone.hpp), dark tones in crosshatch layers; each stroke is pen
// lines. Paint order is occlusion: fills knock out the shapes and strokes below them, strokes
// the shapes below them.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "burin/base/error.hpp"
#include "burin/core/fields.hpp"
#include "burin/core/mask_boolean.hpp"
#include "burin/core/svg_import.hpp"
#include "burin/core/tone.hpp"
#include "burin/core/tone_refine.hpp"
#include "svg_auto_walk.hpp"
#include "svg_document.hpp"
#include "svg_lines.hpp"

namespace burin::core {

namespace {

using svg::Rgb;

// How well a pen draws a colour over white paper: colour = white - c (white - pen) for the
// coverage c that fits best (least squares per channel); what is left over is the residual.
struct PenMatch {
  std::size_t pen = 0;
  double coverage = 0;  // 0..1 of that pen's ink
  double residual = 0;  // 0 = the colour is exactly a tone of the pen
};

struct InkVector {
  double r, g, b;
};

InkVector ink_of(const Rgb& c, double opacity) {
  return {opacity * (1 - c.r), opacity * (1 - c.g), opacity * (1 - c.b)};
}

double coverage_for(const InkVector& d, const Rgb& pen) {
  const InkVector k = ink_of(pen, 1);
  const double kk = k.r * k.r + k.g * k.g + k.b * k.b;
  if (!(kk > 0)) return 0;
  return std::clamp((d.r * k.r + d.g * k.g + d.b * k.b) / kk, 0.0, 1.0);
}

PenMatch match_pen(const Rgb& colour, double opacity, const std::vector<Rgb>& pens) {
  const InkVector d = ink_of(colour, opacity);
  PenMatch best;
  best.residual = 1e300;
  for (std::size_t i = 0; i < pens.size(); ++i) {
    const double c = coverage_for(d, pens[i]);
    const InkVector k = ink_of(pens[i], 1);
    const double r = std::hypot(d.r - c * k.r, d.g - c * k.g, d.b - c * k.b);
    if (r < best.residual - 1e-12) best = {i, c, r};
  }
  return best;
}

// Far enough from every pen to say so (ink-vector distance, 0..sqrt 3): red (#ff0000) is
// 0.38 from a red fineliner (#c0392b) but 0.82 from black.
constexpr double kNoPenNear = 0.5;

struct Pens {
  std::vector<InkPen> pens;
  std::vector<Rgb> colours;
  std::set<std::string> warned;

  std::size_t choose(const Rgb& colour, double opacity, const std::string& element,
                     std::vector<std::string>& warnings) {
    const PenMatch m = match_pen(colour, opacity, colours);
    const std::string hex = svg::hex(colour);
    if (m.residual > kNoPenNear && warned.insert(hex).second) {
      const InkPen& p = pens[m.pen];
      warnings.push_back("colour " + hex + " (" + element +
                         ") is near no pen of the profile; "
                         "drawn with pen " +
                         std::to_string(p.number) + " \"" + p.name + "\" (" + p.colour + ")");
    }
    return m.pen;
  }
};

double degrees_to_radians(double d) {
  return d * std::numbers::pi / 180;
}

// The direction of an angle in degrees CCW on the page (y down): (cos a, -sin a).
Tensor angle_tensor(double degrees) {
  const double a = degrees_to_radians(degrees);
  return tensor_of({std::cos(a), -std::sin(a)});
}

// Principal axis of the region's area (second moments of the even-odd curves; holes wound the
// other way subtract).
Tensor long_axis(const std::vector<Polyline>& region) {
  double a = 0, cx = 0, cy = 0, ixx = 0, iyy = 0, ixy = 0;
  for (const Polyline& c : region)
    for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++) {
      const Vec2 p = c[j], q = c[i];
      const double k = cross(p, q);
      a += k / 2;
      cx += (p.x + q.x) * k / 6;
      cy += (p.y + q.y) * k / 6;
      ixx += (p.x * p.x + p.x * q.x + q.x * q.x) * k / 12;
      iyy += (p.y * p.y + p.y * q.y + q.y * q.y) * k / 12;
      ixy += (p.x * q.y + 2 * p.x * p.y + 2 * q.x * q.y + q.x * p.y) * k / 24;
    }
  if (std::abs(a) < 1e-12) return angle_tensor(0);
  cx /= a, cy /= a;
  const double sxx = ixx / a - cx * cx, syy = iyy / a - cy * cy, sxy = ixy / a - cx * cy;
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  return tensor_of({std::cos(theta), std::sin(theta)});
}

// Each cell's direction along the nearest piece of the outline.
void outline_directions(HatchingShape& s) {
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) {
      const Vec2 p = s.cell_centre(c, r);
      double best = 1e300;
      Vec2 dir{1, 0};
      for (const Polyline& k : s.mask)
        for (std::size_t i = 0, j = k.size() - 1; i < k.size(); j = i++) {
          const Vec2 e = k[i] - k[j];
          const double len2 = dot(e, e);
          if (!(len2 > 0)) continue;
          const double t = std::clamp(dot(p - k[j], e) / len2, 0.0, 1.0);
          const double d = distance(p, k[j] + e * t);
          if (d < best) best = d, dir = e;
        }
      s.direction.at(c, r) = tensor_of(dir * (1 / length(dir)));
    }
}

// A fill's shapes: the base shape and its crosshatch layers, each layer with the spacing and
// width the coverage model gives for the fill's tone at each cell. Empty when the fill is
// white everywhere (it still occludes: the caller paints its region).
std::vector<HatchingShape> fill_shapes(const svg::PaintedFill& f, const InkPen& pen,
                                       const Rgb& pen_rgb, int paint_layer, Vec2 canvas) {
  HatchingShape base;
  base.name = f.name;
  base.pen = pen.number;
  base.mask = f.region;
  base.bbox = bbox_of(f.region);
  base.paint_layer = paint_layer;
  const double size = std::max(base.bbox.width(), base.bbox.height());
  // Fine enough for a gradient or an outline-parallel field, never finer than half a mm.
  const double canvas_mm = std::max(canvas.x, canvas.y);
  set_resolution_by_cell(base, std::clamp(size / 40, 0.5, std::max(0.5, canvas_mm / 50)));
  tone::Settings settings;
  settings.pen.nib = pen.nib_width;
  std::vector<tone::Hatch> cells(std::size_t(base.cols) * std::size_t(base.rows));
  int layers = 0;
  for (int r = 0; r < base.rows; ++r)
    for (int c = 0; c < base.cols; ++c) {
      double opacity = 1;
      const Rgb colour = f.paint.colour_at(base.cell_centre(c, r), &opacity);
      const double tone = coverage_for(ink_of(colour, opacity), pen_rgb);
      tone::Hatch& h = cells[std::size_t(r) * std::size_t(base.cols) + std::size_t(c)];
      h = tone::hatch_for(tone, settings);
      layers = std::max(layers, h.layers);
    }
  if (layers == 0) return {};
  base.width = ScalarGrid(base.cols, base.rows, 0.0);
  base.spacing = ScalarGrid(base.cols, base.rows, 0.0);
  switch (f.direction.mode) {
    case svg::DirectionChoice::angle:
      base.direction = TensorGrid(base.cols, base.rows, angle_tensor(f.direction.degrees));
      break;
    case svg::DirectionChoice::long_axis:
      base.direction = TensorGrid(base.cols, base.rows, long_axis(f.region));
      break;
    case svg::DirectionChoice::outline:
      base.direction = TensorGrid(base.cols, base.rows, Tensor{});
      outline_directions(base);
      break;
  }
  std::vector<HatchingShape> out{base};
  if (layers > 1) {
    std::vector<HatchingShape> copies = crosshatch_copies(base, degrees_to_radians(90), layers - 1);
    out.insert(out.end(), copies.begin(), copies.end());
  }
  std::vector<std::vector<double>> wanted(std::size_t(layers),
                                          std::vector<double>(cells.size(), 0.0));
  for (int k = 0; k < layers; ++k) {
    HatchingShape& s = out[std::size_t(k)];
    for (std::size_t i = 0; i < cells.size(); ++i) {
      s.spacing.values[i] = cells[i].spacing;
      s.width.values[i] = cells[i].layers > k ? cells[i].width : 0.0;
      if (cells[i].layers > k)
        wanted[std::size_t(k)][i] = tone::layer_coverage(
            tone::drawn_width(cells[i].width, cells[i].width, settings.pen), cells[i].spacing);
    }
  }
  // A gradient's spacing changes along the marks, where the engine packs them closer than the
  // field asks (docs/tone.md, "Refinement"): close the loop on the measured ink. A flat fill
  // comes out at its tone as it is.
  if (f.paint.gradient()) refine_tone_spacing(out, wanted, settings, canvas.x, canvas.y, 2);
  return out;
}

// The page a stroke paints: every segment of its lines grown by half its width (round joins
// and ends), as mask curves. A stroke paints over what lies below it, as a fill does.
std::vector<Polyline> stroke_area(const svg::PaintedStroke& st) {
  PaintedRegion area;
  constexpr double kThin = 1e-4;  // mm: a segment as a sliver, so it is a region to grow
  for (const Polyline& line : st.lines)
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Vec2 a = line[i], b = line[i + 1], d = b - a;
      const double len = length(d);
      if (!(len > 0)) continue;
      const Vec2 n{-d.y * kThin / len, d.x * kThin / len};
      area.paint({Polyline{a + n, b + n, b - n, a - n}}, st.width / 2);
    }
  return area.empty() ? std::vector<Polyline>{} : area.outline();
}

Rgb rgb_of(const std::string& hex, const std::string& pen_name) {
  try {
    return svg::parse_colour(hex);
  } catch (const svg::SvgSyntaxError& e) {
    throw InputError("", "pen \"" + pen_name + "\"", e.what());
  }
}

}  // namespace

Scene parse_svg_auto(const std::string& text, const std::string& file,
                     const SvgImportOptions& options) {
  if (!(options.tolerance > 0)) throw InputError(file, "", "flattening tolerance must be positive");
  pugi::xml_document doc;
  if (!doc.load_buffer(text.data(), text.size())) {
    SvgImportOptions layers = options;  // the layer reader's message says where it broke
    layers.mode = SvgMode::layers;
    return parse_svg_scene(text, file, layers);
  }
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "svg")
    throw InputError(file, "",
                     "not an SVG document (root element <" + std::string(root.name()) + ">)");
  svg::Frame frame;
  svg::DirectionChoice doc_direction;
  try {
    frame = svg::document_frame(root);
    if (const pugi::xml_attribute a = root.attribute("data-burin-angle"))
      doc_direction = svg::parse_direction(a.value());
  } catch (const svg::SvgSyntaxError& e) {
    throw InputError(file, "<svg>", e.what());
  }
  if (std::isfinite(options.angle)) doc_direction = {svg::DirectionChoice::angle, options.angle};
  svg::PaintedDrawing drawing =
      svg::read_painted(root, frame.to_mm, options.tolerance, doc_direction, file);

  Scene scene;
  scene.source = file;
  scene.canvas_width = frame.width_mm;
  scene.canvas_height = frame.height_mm;
  scene.warnings = std::move(drawing.warnings);
  Pens pens;
  pens.pens = options.pens.empty() ? std::vector<InkPen>{InkPen{}} : options.pens;
  for (const InkPen& p : pens.pens) pens.colours.push_back(rgb_of(p.colour, p.name));

  // Fills bottom first; `white` marks the shapes that only occlude.
  const Vec2 canvas{frame.width_mm, frame.height_mm};
  std::vector<char> inked;
  for (std::size_t i = 0; i < drawing.order.size(); ++i) {
    if (!drawing.order[i].is_fill) {  // a stroke covers the fills painted before it
      HatchingShape cover;
      cover.mask = stroke_area(drawing.strokes[drawing.order[i].index]);
      if (cover.mask.empty()) continue;
      cover.bbox = bbox_of(cover.mask);
      cover.paint_layer = int(i);
      scene.shapes.push_back(std::move(cover));
      inked.push_back(0);
      continue;
    }
    const svg::PaintedFill& f = drawing.fills[drawing.order[i].index];
    double opacity = 1;
    f.paint.colour_at({0, 0}, &opacity);
    const std::size_t p =
        pens.choose(f.paint.darkest(), f.paint.gradient() ? 1 : opacity, f.where, scene.warnings);
    std::vector<HatchingShape> shapes =
        fill_shapes(f, pens.pens[p], pens.colours[p], int(i), canvas);
    if (shapes.empty()) {  // white: paints paper over what is below
      HatchingShape blank;
      blank.name = f.name;
      blank.mask = f.region;
      blank.bbox = bbox_of(f.region);
      blank.paint_layer = int(i);
      shapes.push_back(std::move(blank));
      inked.push_back(0);
    } else {
      inked.insert(inked.end(), shapes.size(), 1);
    }
    for (HatchingShape& s : shapes) scene.shapes.push_back(std::move(s));
  }
  resolve_occlusion(scene);
  for (std::size_t i = scene.shapes.size(); i-- > 0;)
    if (!inked[i]) scene.shapes.erase(scene.shapes.begin() + std::ptrdiff_t(i));

  // Strokes, cut where a fill painted later covers them (top of the page down).
  PaintedRegion above;
  std::vector<Polyline> above_curves;
  bool stale = false;
  std::vector<PenLine> lines;
  for (std::size_t i = drawing.order.size(); i-- > 0;) {
    const svg::Painted& item = drawing.order[i];
    if (item.is_fill) {
      above.paint(drawing.fills[item.index].region, 0);
      stale = true;
      continue;
    }
    const svg::PaintedStroke& st = drawing.strokes[item.index];
    const std::size_t p =
        pens.choose(st.colour, st.opacity, "stroke of " + st.where, scene.warnings);
    if (coverage_for(ink_of(st.colour, st.opacity), pens.colours[p]) <= 1.0 / 255) continue;
    if (stale) above_curves = above.outline(), stale = false;
    std::vector<PenLine> mine;
    for (const Polyline& line : st.lines) {
      std::vector<Polyline> pieces = above_curves.empty()
                                         ? std::vector<Polyline>{line}
                                         : svg::cut_line(line, above_curves, false);
      for (Polyline& piece : pieces)
        mine.push_back({"stroke " + st.name, pens.pens[p].number, st.width, std::move(piece)});
    }
    lines.insert(lines.begin(), mine.begin(), mine.end());
  }
  scene.lines = std::move(lines);
  return scene;
}

}  // namespace burin::core
