// Scene JSON version 1 (docs/scene-format.md) to the scene model: one shape at a time, then its
// "ops" recipe replayed (burin/core/ops.hpp).
#include <algorithm>
#include <cmath>

#include "burin/core/fields.hpp"
#include "burin/core/ops.hpp"
#include "burin/core/shape_view.hpp"
#include "scene_json_detail.hpp"

namespace burin::core::scene_json {

namespace {

BBox read_bbox(const json& v, const At& at) {
  if (!v.is_array() || v.size() != 4)
    at.fail("expected [x0, y0, x1, y1] in mm, got " + type_name(v));
  const BBox b{number(v[0], at / 0), number(v[1], at / 1), number(v[2], at / 2),
               number(v[3], at / 3)};
  if (!(b.x0 < b.x1 && b.y0 < b.y1)) at.fail("expected x0 < x1 and y0 < y1");
  return b;
}

std::pair<int, int> default_resolution(const BBox& b, const Scene& scene) {
  double cell = default_cell_mm(scene.canvas_width, scene.canvas_height);
  // A bbox far larger than the canvas gets coarser cells, not more than kMaxGridCells of them.
  const double natural = std::ceil(b.width() / cell) * std::ceil(b.height() / cell);
  if (natural > kMaxGridCells) cell *= std::sqrt(natural / kMaxGridCells) * (1 + 1e-9);
  // A shape far larger than its canvas: coarser cells, so the grid stays within the cell
  // limit (1e6 x 1e6 cells of a 1e6 mm circle asked for 8 TB), and the budget check names it.
  const double area = b.width() * b.height();
  if (area / (cell * cell) > 0.25 * double(kMaxGridCells))
    cell = std::max(cell, std::sqrt(area / (0.25 * double(kMaxGridCells))));
  auto cells = [&](double extent) {
    return int(std::clamp(std::ceil(extent / cell - 1e-9), 1.0, double(kMaxGridCells)));
  };
  int cols = cells(b.width()), rows = cells(b.height());
  while (long(cols) * rows > kMaxGridCells) (cols > rows ? cols : rows) -= 1;
  return {cols, rows};
}

std::pair<int, int> read_resolution(const json& v, const At& at) {
  if (!v.is_array() || v.size() != 2) at.fail("expected [cols, rows], got " + type_name(v));
  const long cols = integer(v[0], at / 0, 1, kMaxGridCells);
  const long rows = integer(v[1], at / 1, 1, kMaxGridCells);
  if (cols * rows > kMaxGridCells)
    at.fail(std::to_string(cols) + " x " + std::to_string(rows) + " cells exceed the limit of " +
            std::to_string(kMaxGridCells) + " cells");
  return {int(cols), int(rows)};
}

double min_value(const ScalarGrid& g) {
  return *std::min_element(g.values.begin(), g.values.end());
}

// The engine stores every mark point; refuse scenes that could not fit in memory.
void check_points(const BBox& bbox, double spacing, double step_option, const At& at) {
  const double step = step_option > 0 ? step_option : spacing;
  const double points = bbox.width() * bbox.height() / (spacing * step);
  if (points > kMaxMarkPoints)
    (at / (step_option > 0 ? "step" : "spacing"))
        .fail("spacing " + format_short(spacing) + " mm and step " + format_short(step) +
              " mm over a " + format_short(bbox.width()) + " x " + format_short(bbox.height()) +
              " mm bbox need about " + format_short(points) + " mark points, above the limit of " +
              format_short(kMaxMarkPoints) + " (bbox area / (spacing x step))");
}

void check_budget(const HatchingShape& s, const At& at) {
  if (!s.spacing.values.empty()) check_points(s.bbox, min_value(s.spacing), s.step, at);
}

// The smallest spacing the JSON gives (a number, or a grid's values), before any grid is
// built: a bbox of 1e5 mm used to expand its fields to 23,810 x 23,810 cells (7 GB) before
// the mark-point budget refused it. 0 if none is readable yet (the full check follows).
double raw_min_spacing(const json* spacing) {
  if (!spacing) return 0;
  if (spacing->is_number()) return spacing->get<double>();
  double lo = 0;
  if (const json* values = spacing->is_object() ? find(*spacing, "values") : nullptr)
    if (values->is_array())
      for (const json& x : *values)
        if (x.is_number() && x.get<double>() > 0 && (lo == 0 || x.get<double>() < lo))
          lo = x.get<double>();
  return lo;
}

// mm; the default halo comes from the scene's own "halo" key.
double read_halo(const json& v, const At& at) {
  const double halo = number(v, at);
  if (!(halo >= 0 && halo <= kMaxHalo))
    at.fail("expected a halo in mm, 0 ... " + format_short(kMaxHalo) + ", got " +
            format_short(halo));
  return halo;
}

// A field of fractions (choppiness, opacity): a number or a grid, each value in [0, hi].
ScalarGrid fraction_field(const json& v, const At& at, int cols, int rows, double hi) {
  ScalarGrid g = scalar_field(v, at, cols, rows, 0.0, "(a fraction)");
  for (std::size_t i = 0; i < g.values.size(); ++i)
    if (g.values[i] > hi) {
      const At where = v.is_number() ? at : at / "values";
      where.fail("expected values from 0 to " + format_short(hi) + ", got " +
                 format_short(g.values[i]));
    }
  return g;
}

// mm of a soft mask's feather (docs/scene-format.md), > 0.
double read_feather(const json& v, const At& at) {
  const double f = number(v, at);
  if (!(f > 0 && f <= kMaxTaper))
    at.fail("expected a feather width in mm, above 0 and at most " + format_short(kMaxTaper) +
            ", got " + format_short(f));
  return f;
}

// Choppiness and opacity on the shape's final grid (ops may have regridded it).
void regrid_extras(HatchingShape& s) {
  const std::size_t cells = std::size_t(s.cols) * std::size_t(s.rows);
  for (ScalarGrid* g : {&s.choppiness, &s.opacity})
    if (!g->values.empty() && g->size() != cells) *g = resample(*g, s.cols, s.rows);
}

bool read_bool(const json& v, const At& at) {
  if (!v.is_boolean()) at.fail("expected true or false, got " + type_name(v));
  return v.get<bool>();
}

HatchingShape read_shape(const json& v, const At& at, const Scene& scene, bool creates,
                         double scene_halo) {
  expect_keys(v, at,
              {"name", "pen", "mask", "barriers", "bbox", "resolution", "width", "spacing",
               "direction", "choppiness", "opacity", "feather", "step", "occludes", "halo", "ops"});
  HatchingShape s;
  const json& name = require(v, at, "name");
  if (!name.is_string() || name.get<std::string>().empty())
    (at / "name").fail("expected a non-empty string, got " + type_name(name));
  s.name = name.get<std::string>();
  // A name is printed in messages and written into G-code comments and SVG: no control bytes
  // (an escape sequence would reach the terminal; \u0000 cut the name short).
  for (std::size_t i = 0; i < s.name.size(); ++i)
    if (static_cast<unsigned char>(s.name[i]) < 0x20 || s.name[i] == 0x7f)
      (at / "name")
          .fail("expected a name without control characters, found byte " +
                std::to_string(static_cast<unsigned char>(s.name[i])) + " at position " +
                std::to_string(i));
  if (const json* pen = find(v, "pen")) s.pen = int(integer(*pen, at / "pen", 1, kMaxPen));

  if (creates) {
    // The create op sets mask and bbox; a second source for them would be silently dropped.
    for (const char* key : {"mask", "bbox"})
      if (find(v, key))
        (at / key).fail("not allowed: the shape's first op creates its mask and bbox");
  } else {
    s.mask = polylines(require(v, at, "mask"), at / "mask", 1);
    if (s.mask.empty()) (at / "mask").fail("expected at least one closed curve");
    validate_mask(s.mask, at / "mask");
    s.bbox = bbox_of(s.mask);
    if (const json* b = find(v, "bbox")) s.bbox = read_bbox(*b, at / "bbox");
  }
  if (const json* b = find(v, "barriers")) read_barriers(*b, at / "barriers", s);

  if (const json* r = find(v, "resolution"))
    std::tie(s.cols, s.rows) = read_resolution(*r, at / "resolution");
  else if (!creates)
    std::tie(s.cols, s.rows) = default_resolution(s.bbox, scene);
  // A created shape has no grid yet: its fields are uniform 1 x 1 grids the create op expands.
  const int gc = std::max(s.cols, 1), gr = std::max(s.rows, 1);
  auto uniform_only = [&](const char* key) {
    const json* f = find(v, key);
    if (creates && f && f->is_object())
      (at / key).fail("expected a uniform value: the shape's first op creates its grid");
    return f;
  };
  const json* width = uniform_only("width");
  const json* spacing = uniform_only("spacing");
  const json* direction = uniform_only("direction");
  const json default_width = 0.5, default_spacing = 2.0, default_direction = -45.0;
  if (!creates) {
    width = &require(v, at, "width");
    spacing = &require(v, at, "spacing");
    direction = &require(v, at, "direction");
  }
  if (const json* step = find(v, "step")) {
    s.step = number(*step, at / "step");
    if (s.step < kMinStep)
      (at / "step")
          .fail("expected a step >= " + format_short(kMinStep) + " mm, got " +
                format_short(s.step));
    if (s.step > kMaxLength)
      (at / "step")
          .fail("expected a step <= " + format_short(kMaxLength) + " mm, got " +
                format_short(s.step));
    // Every mark has two points at least, one step apart: a step longer than the shape gives
    // no marks at all.
    const double size = creates ? 0 : std::hypot(s.bbox.width(), s.bbox.height());
    if (!creates && s.step > size)
      (at / "step")
          .fail("a step of " + format_short(s.step) + " mm is longer than the shape (" +
                format_short(size) + " mm across): no mark would have two points");
  }
  if (const double early = raw_min_spacing(spacing); !creates && early >= kMinSpacing)
    check_points(s.bbox, early, s.step, at);
  s.width = scalar_field(width ? *width : default_width, at / "width", gc, gr, 0.0, "mm");
  s.spacing =
      scalar_field(spacing ? *spacing : default_spacing, at / "spacing", gc, gr, kMinSpacing, "mm");
  s.direction =
      direction_field(direction ? *direction : default_direction, at / "direction", gc, gr);
  // Paper 8.3's fields, on the grid given here; replay_ops' caller regrids them at the end.
  if (const json* c = uniform_only("choppiness"))
    s.choppiness = fraction_field(*c, at / "choppiness", gc, gr, kMaxChoppiness);
  if (const json* o = uniform_only("opacity"))
    s.opacity = fraction_field(*o, at / "opacity", gc, gr, 1.0);
  if (const json* o = find(v, "occludes")) s.occludes = read_bool(*o, at / "occludes");
  s.halo = scene_halo;
  if (const json* h = find(v, "halo")) s.halo = read_halo(*h, at / "halo");
  if (!creates) check_budget(s, at);
  return s;
}

}  // namespace

Scene scene_from_json(const json& doc, const std::string& file, const std::string& scene_dir) {
  const At root{&file, ""};
  expect_keys(doc, root, {"burin", "canvas", "occlusion", "halo", "shapes"});
  const json& version = require(doc, root, "burin");
  if (!version.is_number() || version.get<double>() != 1.0)
    (root / "burin").fail("expected the format version 1, got " + version.dump());
  Scene scene;
  scene.source = file;
  const json& canvas = require(doc, root, "canvas");
  expect_keys(canvas, root / "canvas", {"width", "height"});
  for (const char* key : {"width", "height"}) {
    const At at = root / "canvas" / key;
    const double d = number(require(canvas, root / "canvas", key), at);
    if (!(d > 0)) at.fail("expected a positive size in mm, got " + format_short(d));
    (key[0] == 'w' ? scene.canvas_width : scene.canvas_height) = d;
  }
  if (const json* o = find(doc, "occlusion")) {
    if (!o->is_string() || (*o != "paint-order" && *o != "none"))
      (root / "occlusion").fail("expected \"paint-order\" or \"none\", got " + o->dump());
    scene.occlusion = *o == "none" ? Occlusion::none : Occlusion::paint_order;
  }
  const json* halo = find(doc, "halo");
  const double scene_halo = halo ? read_halo(*halo, root / "halo") : 0.0;
  const json& shapes = require(doc, root, "shapes");
  if (!shapes.is_array())
    (root / "shapes").fail("expected an array of shapes, got " + type_name(shapes));
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const At at = root / "shapes" / i;
    const json* ops = shapes[i].is_object() ? find(shapes[i], "ops") : nullptr;
    if (ops && !ops->is_array())
      (at / "ops").fail("expected an array of operations, got " + type_name(*ops));
    const bool creates = ops && ops_create_shape(*ops);
    HatchingShape base = read_shape(shapes[i], at, scene, creates, scene_halo);
    // The feather acts on the mask the recipe leaves (before occlusion cuts it).
    const json* feather_key = find(shapes[i], "feather");
    const double feather = feather_key ? read_feather(*feather_key, at / "feather") : 0.0;
    base.paint_layer = int(i);  // crosshatch copies inherit it: layers of one shape
    if (!ops) {
      regrid_extras(base);
      if (feather > 0) apply_feather(base, feather);
      scene.shapes.push_back(std::move(base));
      continue;
    }
    for (HatchingShape& s :
         replay_ops(std::move(base), *ops, scene, file, (at / "ops").path, scene_dir)) {
      check_budget(s, at);  // ops may grow the bbox or refine the spacing
      regrid_extras(s);
      if (feather > 0) apply_feather(s, feather);
      scene.shapes.push_back(std::move(s));
    }
  }
  resolve_occlusion(scene);
  return scene;
}

}  // namespace burin::core::scene_json
