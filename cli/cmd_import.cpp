// burin import drawing.svg -o scene.json: an Inkscape drawing to a scene file (docs/inkscape.md).
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "burin/base/atomic_file.hpp"
#include "burin/core/svg_import.hpp"
#include "commands.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::cli {

namespace {

struct ImportArgs {
  std::string drawing, output;
  double tolerance = SvgImportOptions{}.tolerance;  // mm
};

void run_import(const ImportArgs& args) {
  // Validated like any scene before anything is written.
  SvgImportOptions options;
  options.tolerance = args.tolerance;
  const nlohmann::json scene = import_svg_json(args.drawing, options);
  if (args.output == "-") {
    write_scene_json(std::cout, scene);
    return;
  }
  write_file_atomically(args.output, [&](std::ostream& out) { write_scene_json(out, scene); });
  const std::size_t shapes = scene["shapes"].size();
  std::fprintf(stderr, "%s: %zu hatching shape%s\n", args.output.c_str(), shapes,
               shapes == 1 ? "" : "s");
}

}  // namespace

void add_import_command(CLI::App& app) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* cmd = app.add_subcommand("import", "Turn an Inkscape SVG drawing into a scene file");
  cmd->add_option("DRAWING", args->drawing, "SVG file (one layer per hatching shape)")->required();
  cmd->add_option("-o,--output", args->output, "scene JSON to write ('-' for standard output)")
      ->required();
  cmd->add_option("--tolerance", args->tolerance,
                  "largest distance in mm between a curve and its flattened polyline")
      ->check(CLI::Range(0.001, 10.0))
      ->capture_default_str();
  cmd->footer(
      "Examples:\n"
      "  burin import drawing.svg -o scene.json\n"
      "  burin import drawing.svg -o - --tolerance 0.02 | less\n"
      "Every command that takes a scene also takes the SVG directly:\n"
      "  burin hatch drawing.svg -o marks.svg\n"
      "The drawing convention (layers, labels mask/barrier/guide/source, data-burin-* "
      "attributes) is in docs/inkscape.md.");
  cmd->callback([args] { run_import(*args); });
}

}  // namespace burin::cli
