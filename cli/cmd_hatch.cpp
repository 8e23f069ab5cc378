// burin hatch SCENE -o marks.json|marks.svg: the streamline engine on a whole scene.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

#include "burin/base/atomic_file.hpp"
#include "burin/base/error.hpp"
#include "burin/base/text_file.hpp"
#include "burin/core/hatch.hpp"
#include "burin/core/marks_io.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/core/svg_auto_layout.hpp"
#include "burin/machine/profile.hpp"
#include "commands.hpp"
#include "pipeline.hpp"
#include "progress.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::cli {

namespace {

struct HatchArgs {
  std::string scene, output, seeding = "neighbour", machine;
  DrawingArgs drawing;
  double step = 0;  // mm; 0 = each shape's own
  bool stats = false, show_mask = false, quiet = false;
  PictureArgs picture;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  std::string tail = s.substr(s.size() - suffix.size());
  for (char& c : tail) c = char(std::tolower(static_cast<unsigned char>(c)));
  return tail == suffix;
}

// The loader bounds each shape's own step; a --step override gets the same memory budget.
void check_step_budget(const Scene& scene, double step) {
  constexpr double kMaxMarkPoints = 5e7;  // as docs/scene-format.md, "Limits"
  if (step <= 0) return;
  if (step < 0.01) throw InputError("--step", "", "expected at least 0.01 mm");
  for (const HatchingShape& s : scene.shapes) {
    if (s.spacing.values.empty()) continue;
    const double spacing = *std::min_element(s.spacing.values.begin(), s.spacing.values.end());
    const double points = s.bbox.width() * s.bbox.height() / (spacing * step);
    if (points > kMaxMarkPoints)
      throw InputError("--step", "",
                       "step " + std::to_string(step) + " mm on shape \"" + s.name +
                           "\" needs about " + std::to_string(long(points)) +
                           " mark points, above the limit of 5e7");
  }
}

void run_hatch(const HatchArgs& args) {
  const bool svg = ends_with(args.output, ".svg");
  // Standard output ("-", /dev/stdout) has no extension: it gets the marks JSON.
  const bool to_stdout = args.output == "-" || args.output == "/dev/stdout";
  if (!svg && !to_stdout && !ends_with(args.output, ".json"))
    throw InputError(args.output, "",
                     "output must end in .json (marks) or .svg (picture), or be - (JSON on "
                     "standard output)");
  // The machine's pens are the colours an auto-mode drawing maps to (generic without --machine).
  const Scene scene =
      load_drawing(args.scene, args.drawing,
                   load_machine_profile(args.machine.empty() ? "generic-grbl-servo" : args.machine),
                   args.quiet, args.picture);
  check_step_budget(scene, args.step);
  HatchOptions options;
  options.seeding = seeding_of(args.seeding);
  options.step = args.step;

  // Marks of a drawing carry the way back into it (its user units, and the layer or, in auto
  // mode, the element each mark came from), so that the extension's Hatch shows them in place.
  std::optional<SvgLayout> layout;
  if (svg && ends_with(args.scene, ".svg")) {
    const std::string text = read_text_file(args.scene);
    layout = !args.drawing.automatic && svg_uses_layers(text)
                 ? svg_layout(text, args.scene)
                 : svg_auto_layout(text, args.scene, scene);
  }

  MarksSvgOptions picture{args.show_mask, layout ? &*layout : nullptr, {}};
  std::optional<MachineProfile> machine;
  if (!args.machine.empty()) {
    machine = load_machine_profile(args.machine);
    for (const PenProfile& p : machine->pens) picture.pen_colours.emplace_back(p.number, p.colour);
  }

  HatchStats total;
  std::vector<Mark> marks = hatch_with_progress(scene, options, args.quiet, &total);
  if (machine) use_known_pens(marks, *machine);
  write_file_atomically(args.output, [&](std::ostream& out) {
    if (svg)
      write_marks_svg(out, marks, scene, picture);
    else
      write_marks_json(out, marks);
  });
  if (args.stats) {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);  // ru_maxrss: KiB on Linux
    std::printf(
        "marks: %zu\npoints: %zu\narena bytes: %zu (largest shape)\ntime: %.1f ms\n"
        "peak memory: %.1f MiB resident (whole process, marks and output included)\n",
        total.marks, total.points, total.arena_bytes, total.milliseconds,
        double(usage.ru_maxrss) / 1024.0);
    // What the fixed-capacity structures reached (largest shape per figure) against their
    // capacities: the figures the engine's sizing is argued from (docs/firmware.md).
    std::printf(
        "high-water: points %zu / %zu, runs %zu, streamline %zu / %zu points per direction, "
        "neighbour queue %zu / %zu (%zu dropped)\n",
        total.peak_points, total.point_capacity, total.peak_runs, total.peak_line,
        total.line_capacity, total.peak_neighbours, total.neighbour_capacity,
        total.neighbours_dropped);
    if (total.critical_points > 0)
      std::printf("critical points: %zu (of the direction fields; docs/engine.md)\n",
                  total.critical_points);
    // Per shape the spacing range its fields hold (auto mode picks it from the tone).
    for (const HatchingShape& s : scene.shapes) {
      if (s.spacing.values.empty()) continue;
      const auto [lo, hi] = std::minmax_element(s.spacing.values.begin(), s.spacing.values.end());
      std::printf("shape \"%s\" pen %d spacing %.3f..%.3f mm\n", s.name.c_str(), s.pen, *lo, *hi);
    }
    if (!scene.lines.empty()) std::printf("pen lines: %zu\n", scene.lines.size());
  }
}

}  // namespace

void add_hatch_command(CLI::App& app) {
  auto args = std::make_shared<HatchArgs>();
  CLI::App* cmd =
      app.add_subcommand("hatch", "Hatch a scene into marks (JSON data or SVG picture)");
  cmd->add_option("SCENE", args->scene,
                  "scene file: .json (docs/scene-format.md) or .svg "
                  "drawn in Inkscape (docs/inkscape.md), or a picture (.png/.jpg) hatched by "
                  "its tone onto A4 (docs/tone.md)")
      ->required();
  cmd->add_option("-o,--output", args->output,
                  "marks file; the extension picks the format: .json or .svg; - = JSON on stdout")
      ->required();
  cmd->add_option("--seeding", args->seeding, "seed placement: grid, line or neighbour")
      ->check(CLI::IsMember({"grid", "line", "neighbour"}))
      ->capture_default_str();
  cmd->add_option("--step", args->step,
                  "integration step in mm for every shape (default: each shape's \"step\", "
                  "else its smallest spacing)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--machine", args->machine,
                  "machine profile: its pens (colours, nibs) are what an SVG's colours map to in "
                  "auto mode (default generic-grbl-servo), and SVG output draws each pen in its "
                  "colour, as plot, preview and watch do (a pen it lacks: warned, drawn as its "
                  "first pen)");
  add_drawing_options(cmd, args->drawing);
  cmd->add_flag("--stats", args->stats,
                "print marks, points, arena bytes, time and peak resident memory");
  cmd->add_flag("--show-mask", args->show_mask, "SVG output: also draw mask and barrier outlines");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress output");
  add_picture_options(cmd, args->picture);
  cmd->footer(
      "Examples:\n"
      "  burin hatch configs/scenes/fig02-barrier.json -o marks.svg --show-mask\n"
      "  burin hatch scene.json -o marks.json --seeding grid --stats\n"
      "  burin hatch drawing.svg -o marks.svg --step 0.25\n"
      "  burin hatch drawing.svg -o marks.svg --machine hp7475a   # in the plotter's pen colours\n"
      "  burin hatch photo.jpg -o marks.svg --tone-direction image\n"
      "  burin hatch logo.svg -o marks.json --auto --machine hp7475a   # any drawing, by tone\n"
      "Marks JSON: {\"burin\": 1, \"marks\": [{\"shape\": NAME, \"points\": [[x, y, width], ...]}]}"
      " in scene mm.\n"
      "Marks SVG of a .svg drawing: each layer's marks in <g data-burin-source=\"LAYER-ID\">, and\n"
      "data-burin-to-user-units on the marks group maps them back into the drawing.");
  cmd->callback([args] { run_hatch(*args); });
}

}  // namespace burin::cli
