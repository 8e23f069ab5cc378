// Replaying a shape's recipe (docs/operations.md): each op's keys are checked against the op
// registry (op_schema.cpp), its fields read with the registry's ranges here, then the field
// operation (fields.hpp, mask_boolean.hpp) does the work.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "burin/base/error.hpp"
#include "burin/core/fields.hpp"
#include "burin/core/mask_boolean.hpp"
#include "burin/core/ops.hpp"
#include "burin/core/shape_view.hpp"
#include "burin/core/tone_target.hpp"
#include "ops_handlers.hpp"
#include "ops_reader.hpp"
#include "scene_json_detail.hpp"

namespace burin::core {
namespace ops {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A create op's spacing or width when not given: the shape's own (uniform), else the registry's
// default.
double uniform_value(const OpReader& op, const ScalarGrid& g, const char* key) {
  return g.values.empty() ? op.number_default(key) : g.values.front();
}

void check_grid_size(const OpReader& op, const char* key, double cols, double rows) {
  if (cols * rows > double(ops::kMaxGridCells))
    op.fail(key, "the grid would have " + std::to_string(long(cols)) + " x " +
                     std::to_string(long(rows)) + " cells, above the limit of " +
                     std::to_string(ops::kMaxGridCells));
}

GridChoice grid_choice(const OpReader& op, const HatchingShape& base, const BBox& box) {
  GridChoice g;
  g.cols = base.cols;
  g.rows = base.rows;
  if (op.has("cell")) {
    g.cell_mm = op.number("cell");
    check_grid_size(op, "cell", box.width() / g.cell_mm, box.height() / g.cell_mm);
  }
  return g;
}

void require_area(const OpReader& op, const char* key, const BBox& box) {
  if (!(box.width() > 0 && box.height() > 0))
    op.fail(key, "the bounding box has no area (width " + std::to_string(box.width()) +
                     " mm, height " + std::to_string(box.height()) + " mm)");
}

}  // namespace

void create_from_strokes_op(const OpReader& op, const OpContext& cx, Shapes& shapes) {
  const auto strokes = op.strokes("strokes", 2);
  if (strokes.size() != 2) op.fail("strokes", "expected exactly 2 source strokes");
  HatchingShape& s = shapes.front();
  const double spacing = op.number_or("spacing", uniform_value(op, s.spacing, "spacing"));
  const double width = op.number_or("width", uniform_value(op, s.width, "width"));
  const auto widths = op.has("widths") ? op.pair("widths") : std::array{width, width};
  Polyline both = strokes[0];
  both.insert(both.end(), strokes[1].begin(), strokes[1].end());
  const BBox box = bbox_of(both);
  require_area(op, "strokes", box);
  create_from_strokes(s, strokes[0], strokes[1], spacing, widths[0], widths[1],
                      grid_choice(op, s, box), cx.scene.canvas_width, cx.scene.canvas_height);
}

void create_from_curve_op(const OpReader& op, const OpContext& cx, Shapes& shapes) {
  const Polyline curve = op.closed_curve("curve");
  HatchingShape& s = shapes.front();
  const double spacing = op.number_or("spacing", uniform_value(op, s.spacing, "spacing"));
  const double width = op.number_or("width", uniform_value(op, s.width, "width"));
  const Tensor direction = s.direction.values.empty() ? Tensor{} : s.direction.values.front();
  create_from_curve(s, curve, spacing, width, grid_choice(op, s, bbox_of(curve)),
                    cx.scene.canvas_width, cx.scene.canvas_height);
  for (Tensor& t : s.direction.values) t = direction;  // the shape's own uniform direction
}

void mask_op(const OpReader& op, const OpContext&, Shapes& shapes) {
  const Polyline curve = op.closed_curve("curve");
  const bool add = op.name() == "mask_add";
  for (HatchingShape& s : shapes) {
    try {
      s.mask = add ? mask_union(s.mask, curve) : mask_difference(s.mask, curve);
    } catch (const std::invalid_argument& e) {
      op.fail("curve", std::string("cannot edit the mask: ") + e.what());
    }
    if (add) {
      const BBox box = bbox_of(curve);
      const BBox& b = s.bbox;
      const BBox cover{std::min(b.x0, box.x0), std::min(b.y0, box.y0), std::max(b.x1, box.x1),
                       std::max(b.y1, box.y1)};
      check_grid_size(op, "curve", std::ceil(cover.width() / s.cell_w()),
                      std::ceil(cover.height() / s.cell_h()));
      expand_to_cover(s, cover);
    }
  }
}

namespace {
FillField read_field(const OpReader& op) {
  const std::string f = op.choice("field");
  return f == "width"        ? FillField::width
         : f == "spacing"    ? FillField::spacing
         : f == "choppiness" ? FillField::choppiness
         : f == "opacity"    ? FillField::opacity
                             : FillField::direction;
}
}  // namespace

void fill_op(const OpReader& op, const OpContext&, Shapes& shapes) {
  Fill f;
  f.field = read_field(op);
  const std::string kind = op.choice("kind");
  f.kind = kind == "simple"   ? FillKind::simple
           : kind == "linear" ? FillKind::linear
                              : FillKind::radial;
  const bool simple = f.kind == FillKind::simple;
  const bool direction = f.field == FillField::direction;
  // The registry's range is a width's; a spacing has its own floor, choppiness and opacity
  // their ceilings.
  const double lo = f.field == FillField::spacing ? kMinSpacing : 0.0;
  const double hi = f.field == FillField::choppiness ? kMaxChoppiness
                    : f.field == FillField::opacity  ? 1.0
                                                     : kInf;
  if (simple) {
    f.alpha0 = f.alpha1 = op.number("alpha");
    if (!direction) f.value0 = f.value1 = op.number("value", lo, hi);
  } else {
    const auto alphas = op.pair("alphas");
    f.alpha0 = alphas[0];
    f.alpha1 = alphas[1];
    if (!direction) {
      const auto values = op.pair("values", lo, hi);
      f.value0 = values[0];
      f.value1 = values[1];
    }
  }
  if (direction) {
    f.stroke = op.stroke("stroke");
    f.start = f.stroke.front();
    f.end = f.stroke.back();
    if (f.kind == FillKind::radial)
      f.mode = op.choice("mode") == "source" ? RadialMode::source : RadialMode::vortex;
    else if (op.has("mode"))
      op.fail("mode", "only radial direction fills have a mode");
  } else {
    for (const char* key : {"stroke", "mode"})
      if (op.has(key)) op.fail(key, "only direction fills take a stroke and a mode");
  }
  if (!simple && (!direction || op.has("start") || op.has("end"))) {
    f.start = op.point("start");
    f.end = op.point("end");
    if (f.start == f.end) op.fail("end", "expected an end position different from the start");
  }
  for (HatchingShape& s : shapes) apply_fill(s, f);
}

namespace {
std::string resolve(const std::string& dir, const std::string& path) {
  if (path.front() == '/' || dir.empty()) return path;
  return dir.back() == '/' ? dir + path : dir + "/" + path;
}
}  // namespace

void width_from_image_op(const OpReader& op, const OpContext& cx, Shapes& shapes) {
  const std::string path = resolve(cx.scene_dir, op.text("image"));
  const double max_width = op.number("max_width");
  GreyImage image;
  try {
    image = load_grey_png(path);
  } catch (const std::runtime_error& e) {
    op.fail("image", e.what());
  }
  for (HatchingShape& s : shapes) {
    const double cw = 2 * cx.scene.canvas_width / image.width;
    const double ch = 2 * cx.scene.canvas_height / image.height;
    check_grid_size(op, "image", std::round(s.bbox.width() / cw), std::round(s.bbox.height() / ch));
    width_from_image(s, image, max_width, cx.scene.canvas_width, cx.scene.canvas_height);
  }
}

namespace {
// The op's "image": a PNG or JPEG file relative to the scene, or an SVG <image>'s data: URI.
GreyImage read_image(const OpReader& op, const OpContext& cx) {
  const std::string image = op.text("image");
  try {
    if (image.rfind("data:", 0) == 0)  // embedded (an SVG <image>'s data: URI)
      return decode_grey_image(data_uri_bytes(image), "the embedded image");
    return load_grey_image(resolve(cx.scene_dir, image));
  } catch (const std::runtime_error& e) {
    op.fail("image", e.what());
  }
}

// The tone target of a tone op: exactly one of image, tones (rows of numbers) or value.
GreyImage read_tone_source(const OpReader& op, const OpContext& cx) {
  const int given = int(op.has("image")) + int(op.has("tones")) + int(op.has("value"));
  if (given != 1)
    op.fail("",
            "expected exactly one tone target: \"image\" (PNG/JPEG), \"tones\" (rows of "
            "numbers, 0 white .. 1 black) or \"value\" (one tone)");
  if (op.has("image")) return read_image(op, cx);
  if (op.has("value")) return GreyImage{1, 1, {op.number("value")}};
  const auto rows = op.table("tones");
  GreyImage g{int(rows.front().size()), int(rows.size()), {}};
  for (const auto& row : rows) g.darkness.insert(g.darkness.end(), row.begin(), row.end());
  return g;
}
}  // namespace

void tone_op(const OpReader& op, const OpContext& cx, Shapes& shapes) {
  ToneTarget target;
  target.tone = read_tone_source(op, cx);
  const bool on_canvas = op.choice("place") == "canvas";
  // "rect": [[x0, y0], [x1, y1]] places the target on that rectangle (an SVG <image>'s).
  std::optional<BBox> rect;
  if (op.has("rect")) {
    if (op.has("place")) op.fail("rect", "give either \"place\" or \"rect\", not both");
    rect = bbox_of(op.stroke("rect"));
    require_area(op, "rect", *rect);
  }
  ToneOptions o;
  tone::Settings& t = o.settings;
  const std::string drive = op.choice("drive");
  t.drive = drive == "width"  ? tone::Drive::width
            : drive == "both" ? tone::Drive::both
                              : tone::Drive::spacing;
  t.pen.nib = op.number("nib");
  t.pen.passes = int(op.integer("passes"));
  // Not constants ("from the nib", "the shape's cells"): the settings' own 0 = work it out.
  t.width = op.number_or("width", t.width);
  t.max_width = op.number_or("max_width", t.max_width);
  t.spacing = op.number_or("spacing", t.spacing);
  t.min_spacing = op.number_or("min_spacing", t.min_spacing);
  t.max_spacing = op.number_or("max_spacing", t.max_spacing);
  t.max_layers = int(op.integer("layers"));
  t.layer_switch = op.number("layer_switch");
  o.cell = op.number_or("cell", o.cell);
  o.refine = int(op.integer("refine"));
  o.canvas_width = cx.scene.canvas_width;
  o.canvas_height = cx.scene.canvas_height;
  o.image_direction = op.choice("direction") == "image";
  o.direction_sigma = op.number("sigma");
  if (o.image_direction && op.has("value"))
    op.fail("direction", "a constant tone has no edges to take a direction from");
  Shapes out;
  for (const HatchingShape& s : shapes) {
    if (o.cell > 0)
      check_grid_size(op, "cell", std::round(s.bbox.width() / o.cell),
                      std::round(s.bbox.height() / o.cell));
    target.place = rect        ? *rect
                   : on_canvas ? BBox{0, 0, cx.scene.canvas_width, cx.scene.canvas_height}
                               : s.bbox;
    for (HatchingShape& layer : apply_tone(s, target, o)) out.push_back(std::move(layer));
  }
  shapes = std::move(out);
}

namespace {
void check_spacing(const OpReader& op, const char* key, const HatchingShape& s) {
  for (double v : s.spacing.values)
    if (v < kMinSpacing)
      op.fail(key, "the spacing would drop to " + std::to_string(v) + " mm, below " +
                       std::to_string(kMinSpacing) + " mm");
}
}  // namespace

void multiply_op(const OpReader& op, const OpContext&, Shapes& shapes) {
  const FillField field = read_field(op);
  const double e = op.number("factor");
  if (!(e > 0)) op.fail("factor", "expected a factor > 0");
  for (HatchingShape& s : shapes) {
    multiply_field(field == FillField::width ? s.width : s.spacing, e);
    check_spacing(op, "factor", s);
  }
}

void density_op(const OpReader& op, const OpContext&, Shapes& shapes) {
  const double e = op.number("factor");
  for (HatchingShape& s : shapes) {
    multiply_field(s.width, 1 / e);
    multiply_field(s.spacing, 1 / e);
    check_spacing(op, "factor", s);
  }
}

void crosshatch_op(const OpReader& op, const OpContext&, Shapes& shapes) {
  const double angle = op.number("angle") * std::numbers::pi / 180;
  const int layers = int(op.integer("layers"));
  Shapes out;
  for (const HatchingShape& s : shapes) {
    out.push_back(s);
    for (HatchingShape& c : crosshatch_copies(s, angle, layers)) out.push_back(std::move(c));
  }
  shapes = std::move(out);
}

void blend_op(const OpReader& op, const OpContext&, Shapes& shapes) {
  Blend b;
  b.field = read_field(op);
  b.stroke = op.stroke("stroke");
  b.radius = op.number("radius");
  b.alpha = op.number("alpha");
  const bool width = b.field == FillField::width, spacing = b.field == FillField::spacing;
  for (const char* key : {"width", "widths"})
    if (!width && op.has(key)) op.fail(key, "only width blends take widths");
  for (const char* key : {"spacing", "spacings"})
    if (!spacing && op.has(key)) op.fail(key, "only spacing blends take spacings");
  if (width || spacing) {
    const char* one = width ? "width" : "spacing";
    const char* two = width ? "widths" : "spacings";
    if (op.has(two)) {
      const auto v = op.pair(two);
      b.value0 = v[0];
      b.value1 = v[1];
    } else if (op.has(one)) {
      b.value0 = b.value1 = op.number(one);
    } else {
      op.fail("", std::string("missing field \"") + two + "\" (or \"" + one + "\")");
    }
  }
  for (HatchingShape& s : shapes) apply_blend(s, b);
}

void feather_op(const OpReader& op, const OpContext&, Shapes& shapes) {
  const double width = op.number("width");
  for (HatchingShape& s : shapes) apply_feather(s, width);
}

void opacity_image_op(const OpReader& op, const OpContext& cx, Shapes& shapes) {
  // A soft mask as image editors paint one: white keeps the tone, black takes it away. Cells
  // off the picture keep theirs.
  ToneTarget target;
  target.tone = read_image(op, cx);
  const bool on_canvas = op.choice("place") == "canvas";
  for (HatchingShape& s : shapes) {
    target.place = on_canvas ? BBox{0, 0, cx.scene.canvas_width, cx.scene.canvas_height} : s.bbox;
    const std::vector<double> dark = tone_on_grid(s, target);
    ScalarGrid& opacity = scalar_target(s, FillField::opacity);
    for (std::size_t i = 0; i < opacity.values.size(); ++i)
      opacity.values[i] *= 1 - std::clamp(dark[i], 0.0, 1.0);
  }
}

void multi_dir_op(const OpReader& op, const OpContext&, Shapes& shapes) {
  const auto guides = op.strokes("guides", 1);
  for (HatchingShape& s : shapes) apply_multi_dir(s, guides);
}

void barrier_op(const OpReader& op, const OpContext&, Shapes& shapes) {
  // Later ops (blends, multi-dir) respect it as a barrier in the shape does.
  const Polyline curve = op.stroke("curve");
  const BarrierRole role = scene_json::read_barrier_role(op.raw(), {&op.file(), op.path()});
  for (HatchingShape& s : shapes) {
    const bool roles = !role.ordinary() || !s.barrier_roles.empty();
    if (roles) s.barrier_roles.resize(s.barriers.size());  // the earlier ones: ordinary
    s.barriers.push_back(curve);
    if (roles) s.barrier_roles.push_back(role);
  }
}

namespace {
void check_grid(const OpReader& op, const HatchingShape& s) {
  const std::size_t cells = std::size_t(std::max(s.cols, 0)) * std::size_t(std::max(s.rows, 0));
  if (s.cols <= 0 || s.rows <= 0 || s.width.size() != cells || s.spacing.size() != cells ||
      s.direction.size() != cells || !(s.bbox.width() > 0 && s.bbox.height() > 0))
    op.fail("",
            "the shape has no field grid yet: start its recipe with create_from_strokes or "
            "create_from_curve, or give the shape a mask");
}

}  // namespace
}  // namespace ops

using ops::OpReader;

std::vector<HatchingShape> replay_ops(HatchingShape base, const nlohmann::json& ops,
                                      const Scene& scene, const std::string& file,
                                      const std::string& json_path, const std::string& scene_dir) {
  if (!ops.is_array()) throw InputError(file, json_path, "expected an array of operations");
  ops::Shapes shapes{std::move(base)};
  for (std::size_t i = 0; i < ops.size(); ++i) {
    OpReader op(ops[i], file, json_path + "/" + std::to_string(i));
    const ops::OpSpec* spec = ops::find_op(op.name());
    if (spec == nullptr)
      throw InputError(file, json_path + "/" + std::to_string(i) + "/op",
                       "unknown operation \"" + op.name() +
                           "\" (expected one of: " + ops::op_names_sorted() + ")");
    op.bind(*spec);
    if (spec->creates() && i != 0) op.fail("", "a create operation must be the first op");
    if (!spec->creates())
      for (const HatchingShape& s : shapes) ops::check_grid(op, s);
    op.allow_only();
    spec->handler(op, ops::OpContext{scene, file, scene_dir, i}, shapes);
  }
  return shapes;
}

bool ops_create_shape(const nlohmann::json& ops) {
  if (!ops.is_array() || ops.empty() || !ops[0].is_object()) return false;
  const auto it = ops[0].find("op");
  if (it == ops[0].end() || !it->is_string()) return false;
  const ops::OpSpec* spec = ops::find_op(it->get<std::string>());
  return spec != nullptr && spec->creates();
}

}  // namespace burin::core
