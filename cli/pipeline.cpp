#include "pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <string>

#include "burin/base/error.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/core/tone_target.hpp"
#include "progress.hpp"

namespace burin::cli {

using namespace burin::core;   // scenes, marks, fields and the engine
using namespace burin::gcode;  // the planner and the writers

std::vector<Mark> hatch_with_progress(const Scene& scene, const HatchOptions& hatch, bool quiet,
                                      HatchStats* total) {
  Progress progress("shapes", scene.shapes.size(), quiet);
  return hatch_scene(scene, hatch, total, [&](std::size_t shapes_done, std::size_t marks) {
    progress.update(shapes_done, std::to_string(marks) + " marks");
  });
}

void use_known_pens(std::vector<Mark>& marks, const MachineProfile& machine) {
  if (machine.pens.empty()) return;
  std::set<int> known, warned;
  for (const PenProfile& p : machine.pens) known.insert(p.number);
  for (Mark& m : marks) {
    if (known.count(m.pen)) continue;
    const PenProfile& used = machine.pen(m.pen);
    const int asked = m.pen;
    m.pen = used.number;
    if (!warned.insert(m.shape_index).second) continue;
    std::fprintf(stderr,
                 "warning: shape \"%s\" uses pen %d, which %s does not have (pens %d-%d): drawn "
                 "with pen %d (%s)\n",
                 m.shape.c_str(), asked, machine.name.c_str(), *known.begin(), *known.rbegin(),
                 used.number, used.name.c_str());
  }
}

void add_drawing_options(CLI::App* cmd, DrawingArgs& a) {
  cmd->add_flag("--auto", a.automatic,
                "SVG: hatch every filled object by its tone and draw every stroke, whatever "
                "the labels (the default for a drawing without burin layers; "
                "docs/any-drawing.md)");
  cmd->add_option("--angle", a.angle,
                  "SVG auto mode: hatching angle in degrees (CCW on the page) of every fill "
                  "without its own data-burin-angle (default: the document's, else 45)");
}

SvgImportOptions svg_options(const DrawingArgs& a, const MachineProfile& machine) {
  SvgImportOptions o;
  o.mode = a.automatic ? SvgMode::automatic : SvgMode::detect;
  o.angle = a.angle;
  for (const PenProfile& p : machine.pens)
    o.pens.push_back({p.number, p.name, p.colour, p.nib_width});
  return o;
}

Scene load_drawing(const std::string& path, const DrawingArgs& a, const MachineProfile& machine,
                   bool quiet, const PictureArgs& picture) {
  Scene scene = load_scene_or_picture(path, picture, &machine, svg_options(a, machine));
  if (!quiet)
    for (const std::string& w : scene.warnings)
      std::fprintf(stderr, "burin: warning: %s: %s\n", path.c_str(), w.c_str());
  return scene;
}

Plan plan_scene_file(const std::string& scene_path, const MachineProfile& machine,
                     const PlanOptions& options, const HatchOptions& hatch,
                     const LayoutOptions& layout, bool quiet, const PictureArgs& picture,
                     const DrawingArgs& drawing) {
  const Scene scene = load_drawing(scene_path, drawing, machine, quiet, picture);
  std::vector<Mark> marks = hatch_with_progress(scene, hatch, quiet);
  use_known_pens(marks, machine);
  const Placement placement =
      place_drawing(machine, layout, {scene.canvas_width, scene.canvas_height}, ink_box(marks));
  if (!quiet) std::fprintf(stderr, "%s\n", placement_summary(placement).c_str());
  Plan plan;
  {
    Progress progress("marks", marks.size(), quiet);
    progress.update(0, "planning");
    try {
      plan = plan_marks(marks, machine, options, placement);
    } catch (const InputError& e) {
      if (!e.file().empty()) throw;
      throw InputError(scene_path, "", e.what());  // the planner names the shape, not the file
    }
    progress.update(marks.size(), std::to_string(plan.paths.size()) + " pen paths");
  }
  if (!quiet)
    std::fprintf(stderr,
                 "planned %zu marks into %zu pen paths: pen-down %.1f mm, pen-up %.1f mm, "
                 "%zu lifts, about %.0f s\n",
                 marks.size(), plan.paths.size(), plan.stats.pen_down_mm, plan.stats.pen_up_mm,
                 plan.stats.pen_lifts, plan.stats.estimated_seconds);
  return plan;
}

void add_picture_options(CLI::App* cmd, PictureArgs& a) {
  cmd->add_option("--tone-drive", a.drive,
                  "picture input: what the tone moves: spacing, width or both (docs/tone.md)")
      ->check(CLI::IsMember({"spacing", "width", "both"}))
      ->capture_default_str();
  cmd->add_option("--tone-direction", a.direction,
                  "picture input: hatching direction: keep (45 degrees) or image (edge flow)")
      ->check(CLI::IsMember({"keep", "image"}))
      ->capture_default_str();
  cmd->add_option("--tone-layers", a.layers, "picture input: most crosshatch layers (1..8)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_option("--tone-cell", a.cell, "picture input: field cell size, mm")
      ->check(CLI::Range(0.05, 50.0))
      ->capture_default_str();
}

Scene load_scene_or_picture(const std::string& path, const PictureArgs& a,
                            const MachineProfile* machine, const SvgImportOptions& svg) {
  if (!is_picture_path(path)) return load_scene(path, svg);
  PictureOptions o;
  if (machine != nullptr) {
    const PaperProfile& paper = machine->paper(machine->default_paper);
    o.canvas_width = paper.width;
    o.canvas_height = paper.height;
    if (!machine->pens.empty()) o.settings.pen.nib = machine->pen(1).nib_width;
  }
  o.settings.drive = a.drive == "width"  ? tone::Drive::width
                     : a.drive == "both" ? tone::Drive::both
                                         : tone::Drive::spacing;
  o.settings.max_layers = a.layers;
  o.image_direction = a.direction == "image";
  o.cell = a.cell;
  return picture_scene(path, o);
}

Seeding seeding_of(const std::string& name) {
  if (name == "grid") return Seeding::grid;
  if (name == "line") return Seeding::line;
  return Seeding::neighbour;
}

int parse_passes_option(const std::string& text) {
  if (text == "auto") return 0;
  int value = 0;
  for (char c : text) {
    if (c < '0' || c > '9' || value > 999) value = -1;
    if (value < 0) break;
    value = value * 10 + (c - '0');
  }
  if (text.empty() || value < 1 || value > 999)
    throw InputError("", "--passes",
                     "expected auto or a whole number 1..999, got \"" + text + "\"");
  return value;
}

namespace {

// "A,B,..." -> exactly `n` finite numbers, else nullopt.
std::optional<std::vector<double>> numbers(const std::string& text, std::size_t n) {
  std::vector<double> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string part = text.substr(at, comma - at);
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
    out.push_back(v);
    at = comma + 1;
  }
  if (out.size() != n) return std::nullopt;
  return out;
}

}  // namespace

void add_layout_options(CLI::App* cmd, LayoutArgs& a) {
  cmd->add_option("--paper", a.paper,
                  "sheet: a [[paper]] name of the profile, A0..A10, B0..B10, Letter, Legal, "
                  "Tabloid (NAME-landscape turns it), or WxHmm (default: the profile's)");
  cmd->add_option("--orientation", a.orientation,
                  "auto (turn 90 degrees only when that is the only way it fits), portrait or "
                  "landscape (the drawing's top along the sheet's short / long edge)")
      ->check(CLI::IsMember({"auto", "portrait", "landscape"}))
      ->default_str("auto");
  cmd->add_option("--rotate", a.rotate,
                  "turn the drawing 0, 90, 180 or 270 degrees "
                  "counter-clockwise on the sheet (instead of --orientation)");
  a.center_option = cmd->add_option("--center", a.center,
                                    "centre the canvas (bare --center, or --center canvas) or the "
                                    "ink's bounding box (--center ink) inside the margins")
                        ->expected(0, 1);
  cmd->add_flag("--fit", a.fit, "scale uniformly to the largest size inside the margins, centred");
  cmd->add_option("--scale", a.scale, "scale the drawing by F (not with --fit)")->default_str("1");
  cmd->add_option("--offset", a.offset, "move the drawing X,Y mm on the sheet (x right, y down)");
  cmd->add_option("--margin", a.margin,
                  "keep ink MM from every edge, or T,R,B,L mm (default: the profile's margin)");
}

LayoutOptions layout_of(const LayoutArgs& a) {
  LayoutOptions o;
  o.paper = a.paper;
  o.orientation = a.orientation == "portrait"    ? Orientation::portrait
                  : a.orientation == "landscape" ? Orientation::landscape
                                                 : Orientation::automatic;
  if (!a.rotate.empty()) {
    const std::optional<std::vector<double>> r = numbers(a.rotate, 1);
    const int degrees = r ? int(r->front()) : -2;
    if (!r || double(degrees) != r->front() ||
        (degrees != 0 && degrees != 90 && degrees != 180 && degrees != 270))
      throw InputError("", "--rotate",
                       std::string(placement_status_description(PlacementStatus::bad_rotate)) +
                           ", got \"" + a.rotate + "\"");
    o.rotate = degrees;
  }
  if (a.center_option && a.center_option->count() > 0) {
    if (a.center.empty() || a.center == "canvas")
      o.centre = Centring::canvas;
    else if (a.center == "ink")
      o.centre = Centring::ink;
    else
      throw InputError(
          "", "--center",
          "expected canvas or ink, got \"" + a.center +
              "\" (a bare --center goes after the scene file, or use --center canvas)");
  }
  o.fit = a.fit;
  o.scale = a.scale;
  if (!a.offset.empty()) {
    const std::optional<std::vector<double>> v = numbers(a.offset, 2);
    if (!v) throw InputError("", "--offset", "expected X,Y in mm, got \"" + a.offset + "\"");
    o.offset = {(*v)[0], (*v)[1]};
  }
  if (!a.margin.empty()) {
    std::optional<std::vector<double>> v = numbers(a.margin, 1);
    if (v)
      v = std::vector<double>(4, v->front());
    else
      v = numbers(a.margin, 4);
    bool negative = false;
    for (double x : v.value_or(std::vector<double>{})) negative |= x < 0;
    if (!v || negative)
      throw InputError("", "--margin",
                       "expected MM or T,R,B,L (mm, not negative), got \"" + a.margin + "\"");
    o.margin_set = true;
    o.margin = {(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
  }
  return o;
}

}  // namespace burin::cli
