// The op registry (burin/core/op_schema.hpp): the table itself and its text forms.
#include "burin/core/op_schema.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "burin/core/barrier_role.hpp"
#include "burin/core/fields.hpp"
#include "burin/core/tone.hpp"
#include "burin/core/tone_target.hpp"
#include "ops_handlers.hpp"
#include "ops_reader.hpp"
#include "scene_json_detail.hpp"

namespace burin::core::ops {
namespace {

using K = FieldKind;
constexpr double kMinSpacing = ops::kMinSpacing;
// The tone op's constant defaults are the tone library's own (tone.hpp, tone_target.hpp):
// one home for them, which the registry reads rather than restates.
const tone::Settings kTone{};
const ToneOptions kToneOptions{};
// The create ops' cell fallback is a rule, not a constant; its text names fields.hpp's number.
#define BURIN_CELL_FALLBACK "max(canvas)/50"
static_assert(kDefaultCellsAcrossCanvas == 50, "update BURIN_CELL_FALLBACK with the constant");

std::vector<OpSpec> make_registry() {
  return {
      {"create_from_strokes",
       "create-from-strokes",
       "New shape from two source strokes: bbox of both, width and direction interpolated",
       {{.key = "strokes",
         .kind = K::points_list,
         .required = true,
         .help = "source stroke (give exactly two), points",
         .flag = "--stroke"},
        {.key = "spacing",
         .kind = K::number,
         .lo = kMinSpacing,
         .number_default = 2,
         .fallback = "the shape's spacing, else {}",
         .help = "uniform spacing, mm"},
        {.key = "width",
         .kind = K::number,
         .number_default = 0.5,
         .fallback = "the shape's width, else {}",
         .help = "width of both strokes, mm"},
        {.key = "widths",
         .kind = K::pair,
         .fallback = "[width, width]",
         .help = "widths at stroke 0 and stroke 1, \"w0,w1\" mm"},
        {.key = "cell",
         .kind = K::number,
         .lo = 1e-3,
         .fallback = BURIN_CELL_FALLBACK,
         .help = "cell size, mm (default " BURIN_CELL_FALLBACK ")"}},
       "burin shape create_from_strokes s.json --name hill --stroke \"10,10 90,20\" "
       "--stroke \"10,60 90,50\" --spacing 1.5 --widths 0.2,0.8",
       create_from_strokes_op},
      {"create_from_curve",
       "create-from-curve",
       "New shape whose single mask curve is the given closed curve; uniform fields",
       {{.key = "curve", .kind = K::points, .required = true, .help = "closed curve, points"},
        {.key = "spacing",
         .kind = K::number,
         .lo = kMinSpacing,
         .number_default = 2,
         .fallback = "the shape's spacing, else {}",
         .help = "uniform spacing, mm"},
        {.key = "width",
         .kind = K::number,
         .number_default = 0.5,
         .fallback = "the shape's width, else {}",
         .help = "uniform width, mm"},
        {.key = "cell",
         .kind = K::number,
         .lo = 1e-3,
         .fallback = BURIN_CELL_FALLBACK,
         .help = "cell size, mm (default " BURIN_CELL_FALLBACK ")"}},
       "burin shape create_from_curve s.json --name blob --curve \"10,10 80,15 60,70\" "
       "--spacing 2 --width 0.4",
       create_from_curve_op},
      {"mask_add",
       "mask-add",
       "Add the area inside a closed curve to the mask (grows the grid)",
       {{.key = "curve", .kind = K::points, .required = true, .help = "closed curve, points"}},
       "burin shape mask_add s.json --curve \"80,20 120,20 120,60 80,60\"",
       mask_op},
      {"mask_remove",
       "mask-remove",
       "Remove the area inside a closed curve from the mask",
       {{.key = "curve", .kind = K::points, .required = true, .help = "closed curve, points"}},
       "burin shape mask_remove s.json --curve \"40,40 60,40 60,60 40,60\"",
       mask_op},
      {"fill",
       "",
       "Simple, linear or radial fill of width, spacing, direction, choppiness or opacity",
       {{.key = "field",
         .kind = K::choice,
         .required = true,
         .help = "width | spacing | direction | choppiness | opacity",
         .choices = {"width", "spacing", "direction", "choppiness", "opacity"}},
        {.key = "kind",
         .kind = K::choice,
         .required = true,
         .help = "simple | linear | radial",
         .choices = {"simple", "linear", "radial"}},
        {.key = "value",
         .kind = K::number,
         .fallback = "required by simple scalar fills; spacing >= 0.05, choppiness <= 0.9, "
                     "opacity <= 1",
         .help = "simple fill value, mm (choppiness, opacity: a fraction)"},
        {.key = "values",
         .kind = K::pair,
         .fallback = "required by linear/radial scalar fills; ranges as value's",
         .help = "gradient values at start and end, \"a,b\" mm"},
        {.key = "alpha",
         .kind = K::number,
         .hi = 1,
         .number_default = 1,
         .help = "simple fill alpha in [0, 1]"},
        {.key = "alphas",
         .kind = K::pair,
         .hi = 1,
         .number_default = 1,
         .help = "gradient alphas \"a,b\""},
        {.key = "start",
         .kind = K::point,
         .fallback = "direction fills: the stroke's start",
         .help = "gradient start \"x,y\" mm"},
        {.key = "end",
         .kind = K::point,
         .fallback = "direction fills: the stroke's end",
         .help = "gradient end \"x,y\" mm"},
        {.key = "stroke",
         .kind = K::points,
         .fallback = "required by direction fills",
         .help = "direction fills: the stroke, points"},
        {.key = "mode",
         .kind = K::choice,
         .fallback = "source",
         .help = "radial direction: source | vortex",
         .choices = {"source", "vortex"}}},
       "burin shape fill s.json --field width --kind linear --values 0.2,1 --start 0,0 --end "
       "100,0",
       fill_op},
      {"width_from_image",
       "width-from-image",
       "Width from a greyscale PNG mapped onto the canvas (dark = wide); cell = 2 pixels",
       {{.key = "image", .kind = K::path, .required = true, .help = "PNG file"},
        {.key = "max_width", .kind = K::number, .required = true, .help = "width of black, mm"}},
       "burin shape width_from_image s.json --image clouds.png --max-width 0.8",
       width_from_image_op},
      {"multiply",
       "",
       "Multiply the width or spacing field by a factor",
       {{.key = "field",
         .kind = K::choice,
         .required = true,
         .help = "width | spacing",
         .choices = {"width", "spacing"}},
        {.key = "factor",
         .kind = K::number,
         .lo = 1e-6,
         .hi = 1e6,
         .required = true,
         .help = "factor e > 0"}},
       "burin shape multiply s.json --field spacing --factor 1.5",
       multiply_op},
      {"density",
       "",
       "Density change: width and spacing both multiplied by 1/e",
       {{.key = "factor",
         .kind = K::number,
         .lo = 1e-6,
         .hi = 1e6,
         .required = true,
         .help = "density factor e > 0"}},
       "burin shape density s.json --factor 2",
       density_op},
      {"crosshatch",
       "",
       "n copies named <name>#i, direction rotated clockwise by i*angle/n",
       {{.key = "angle",
         .kind = K::number,
         .hi = 90,
         .required = true,
         .help = "angle in [0, 90] degrees"},
        {.key = "layers",
         .kind = K::integer,
         .lo = 1,
         .hi = 16,
         .required = true,
         .help = "number of copies n"}},
       "burin shape crosshatch s.json --angle 45 --layers 1",
       crosshatch_op},
      {"blend",
       "",
       "Blend stroke: local smooth change of a field, stopped by barriers",
       {{.key = "field",
         .kind = K::choice,
         .required = true,
         .help = "width | spacing | direction",
         .choices = {"width", "spacing", "direction"}},
        {.key = "stroke", .kind = K::points, .required = true, .help = "the stroke, points"},
        {.key = "radius",
         .kind = K::number,
         .lo = 1e-6,
         .required = true,
         .help = "effect radius, mm"},
        {.key = "alpha",
         .kind = K::number,
         .hi = 1,
         .number_default = 1,
         .help = "overall alpha in [0, 1]"},
        {.key = "width",
         .kind = K::number,
         .fallback = "width blends: this or widths",
         .help = "width along the stroke, mm"},
        {.key = "widths",
         .kind = K::pair,
         .fallback = "width blends: this or width",
         .help = "widths at the stroke's ends, \"a,b\" mm"},
        {.key = "spacing",
         .kind = K::number,
         .lo = kMinSpacing,
         .fallback = "spacing blends: this or spacings",
         .help = "spacing along the stroke, mm"},
        {.key = "spacings",
         .kind = K::pair,
         .lo = kMinSpacing,
         .fallback = "spacing blends: this or spacing",
         .help = "spacings at the stroke's ends, \"a,b\" mm"}},
       "burin shape blend s.json --field width --stroke \"10,10 50,40\" --radius 15 --widths "
       "0.2,1",
       blend_op},
      {"multi_dir",
       "multi-dir",
       "New direction field from guide strokes, respecting barriers",
       {{.key = "guides",
         .kind = K::points_list,
         .required = true,
         .help = "guide stroke (repeat), points",
         .flag = "--guide"}},
       "burin shape multi_dir s.json --guide \"10,10 90,30\" --guide \"10,60 90,80\"",
       multi_dir_op},
      {"tone",
       "",
       "Tone target (PNG/JPEG or one tone) -> width, spacing and crosshatch layers "
       "(docs/tone.md)",
       {{.key = "image",
         .kind = K::path,
         .fallback = "one of image, tones, value",
         .help = "greyscale PNG or JPEG (dark = ink)"},
        {.key = "tones",
         .kind = K::table,
         .hi = 1,
         .fallback = "one of image, tones, value",
         .help = "rows of tones, 0 white .. 1 black, row 0 at the top",
         .flag = ""},
        {.key = "value",
         .kind = K::number,
         .hi = 1,
         .fallback = "one of image, tones, value",
         .help = "one tone, 0 white .. 1 black"},
        {.key = "place",
         .kind = K::choice,
         .fallback = "bbox",
         .help = "bbox (default) | canvas",
         .choices = {"bbox", "canvas"}},
        {.key = "rect",
         .kind = K::points,
         .fallback = "instead of place: [[x0, y0], [x1, y1]]",
         .help = "the rectangle the target is stretched over (an SVG <image>'s)",
         .flag = ""},
        {.key = "drive",
         .kind = K::choice,
         .fallback = "spacing",
         .help = "spacing (default) | width | both",
         .choices = {"width", "spacing", "both"}},
        {.key = "nib",
         .kind = K::number,
         .lo = 0.01,
         .hi = 20,
         .number_default = kTone.pen.nib,
         .help = "pen nib width, mm"},
        {.key = "passes",
         .kind = K::integer,
         .hi = 64,
         .number_default = double(kTone.pen.passes),
         .help = "planner passes, 0 = auto"},
        {.key = "width",
         .kind = K::number,
         .fallback = "the nib",
         .help = "mark width for the spacing drive, mm"},
        {.key = "max_width",
         .kind = K::number,
         .fallback = "from the nib",
         .help = "widest mark (width/both drives), mm"},
        {.key = "spacing",
         .kind = K::number,
         .lo = kMinSpacing,
         .fallback = "from the nib",
         .help = "fixed spacing (width drive), mm"},
        {.key = "min_spacing",
         .kind = K::number,
         .lo = kMinSpacing,
         .fallback = "from the nib",
         .help = "densest spacing, mm"},
        {.key = "max_spacing",
         .kind = K::number,
         .lo = kMinSpacing,
         .fallback = "from the nib",
         .help = "sparsest spacing, mm"},
        {.key = "layers",
         .kind = K::integer,
         .lo = 1,
         .hi = 8,
         .number_default = double(kTone.max_layers),
         .help = "most crosshatch layers"},
        {.key = "layer_switch",
         .kind = K::number,
         .lo = 0.05,
         .hi = 1,
         .number_default = kTone.layer_switch,
         .help = "per-layer coverage above which one more layer comes in",
         .flag = ""},
        {.key = "cell",
         .kind = K::number,
         .lo = 1e-3,
         .fallback = "the shape's cells",
         .help = "field cell size, mm"},
        {.key = "direction",
         .kind = K::choice,
         .fallback = "keep",
         .help = "keep (default) | image (edge flow)",
         .choices = {"keep", "image"}},
        {.key = "sigma",
         .kind = K::number,
         .hi = 1000,
         .number_default = kToneOptions.direction_sigma,
         .help = "edge-flow smoothing, mm"},
        {.key = "refine",
         .kind = K::integer,
         .hi = 4,
         .number_default = double(kToneOptions.refine),
         .help = "refinement rounds of the coverage against the target",
         .flag = ""}},
       "burin shape tone s.json --image photo.jpg --cell 1 --direction image",
       tone_op},
      {"barrier",
       "",
       "Add a barrier: by default it stops marks and splits every field; with --splits it "
       "only splits those fields and marks cross it (their width jumps at a width barrier)",
       {{.key = "curve", .kind = K::points, .required = true, .help = "open curve, points"},
        {.key = "splits",
         .kind = K::words,
         .fallback = "every field",
         .help = "fields it splits: \"width,spacing,direction\""},
        {.key = "stops",
         .kind = K::boolean,
         .fallback = "true without splits",
         .help = "true | false: marks end at it"},
        {.key = "taper",
         .kind = K::number,
         .hi = scene_json::kMaxTaper,
         .number_default = BarrierRole{}.taper,
         .fallback = "{}; only a stopping barrier tapers",
         .help = "marks ending on it taper over this length, mm"}},
       "burin shape barrier s.json --curve \"50,0 50,100\" --splits width",
       barrier_op},
      {"feather",
       "",
       "Soft mask: the tone fades from 0 at the mask's edge to full over this depth inside it "
       "(carried by the marks' length: the opacity field)",
       {{.key = "width",
         .kind = K::number,
         .lo = 1e-3,
         .hi = scene_json::kMaxTaper,
         .required = true,
         .help = "feather width, mm"}},
       "burin shape feather s.json --width 10",
       feather_op},
      {"opacity_image",
       "opacity-image",
       "Soft mask from a picture (PNG/JPEG): white keeps the tone, black removes it "
       "(multiplies the opacity, averaged per cell)",
       {{.key = "image", .kind = K::path, .required = true, .help = "PNG or JPEG file"},
        {.key = "place",
         .kind = K::choice,
         .fallback = "bbox",
         .help = "stretched over the shape's bbox | the canvas",
         .choices = {"bbox", "canvas"}}},
       "burin shape opacity_image s.json --image vignette.png",
       opacity_image_op},
  };
}

std::string format(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string range(const FieldSpec& f) {
  if (std::isinf(f.hi)) return ">= " + format(f.lo);
  return "in [" + format(f.lo) + ", " + format(f.hi) + "]";
}

std::string choices(const FieldSpec& f) {
  std::string s;
  for (const char* c : f.choices) s += (s.empty() ? "" : " | ") + std::string(c);
  return s;
}

}  // namespace

const std::vector<OpSpec>& op_registry() {
  static const std::vector<OpSpec> registry = make_registry();
  return registry;
}

const OpSpec* find_op(std::string_view name) {
  for (const OpSpec& op : op_registry())
    if (name == op.name) return &op;
  return nullptr;
}

std::string op_names_sorted() {
  std::vector<std::string> names;
  for (const OpSpec& op : op_registry()) names.emplace_back(op.name);
  std::sort(names.begin(), names.end());
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

const FieldSpec* OpSpec::field(std::string_view key) const {
  for (const FieldSpec& f : fields)
    if (key == f.key) return &f;
  return nullptr;
}

std::string field_flag(const FieldSpec& f) {
  if (f.flag != nullptr) return f.flag;
  std::string flag = std::string("--") + f.key;
  for (char& c : flag)
    if (c == '_') c = '-';
  return flag;
}

bool has_number_default(const FieldSpec& f) {
  return !std::isnan(f.number_default);
}

std::string field_default_text(const FieldSpec& f) {
  const std::string text = f.fallback;
  if (!has_number_default(f)) return text;
  const std::string n = format(f.number_default);
  if (text.empty()) return f.kind == K::pair ? "[" + n + ", " + n + "]" : n;
  const std::size_t at = text.find("{}");
  return at == std::string::npos ? text : text.substr(0, at) + n + text.substr(at + 2);
}

std::string field_kind_text(const FieldSpec& f) {
  switch (f.kind) {
    case K::number:
      return "number " + range(f);
    case K::integer:
      return "whole number " + range(f);
    case K::choice:
      return "one of " + choices(f);
    case K::path:
      return "file path";
    case K::words:
      return "array of field names";
    case K::boolean:
      return "true | false";
    case K::point:
      return "point [x, y]";
    case K::pair:
      return "[a, b], each " + range(f);
    case K::points:
      return "points [[x, y], ...]";
    case K::points_list:
      return "strokes [[[x, y], ...], ...]";
    case K::table:
      return "rows of numbers " + range(f);
  }
  return "";
}

namespace {
// A table cell: '|' would end it.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}
}  // namespace

std::string op_fields_markdown() {
  std::string out;
  for (const OpSpec& op : op_registry()) {
    out += "\n### `" + std::string(op.name) + "` fields\n\n" + op.description + ".\n\n";
    out += "| key | accepts | required | default | option | meaning |\n";
    out += "|---|---|---|---|---|---|\n";
    for (const FieldSpec& f : op.fields) {
      const std::string flag = field_flag(f);
      out += "| `" + std::string(f.key) + "` | " + cell(field_kind_text(f)) + " | " +
             (f.required ? "yes" : "") + " | " + cell(field_default_text(f)) + " | " +
             (flag.empty() ? "—" : "`" + flag + "`") + " | " + cell(f.help) + " |\n";
    }
    out += "\nExample: `" + std::string(op.example) + "`\n";
  }
  return out;
}

}  // namespace burin::core::ops
