// burin gcode | hpgl | svg | stats: scene -> marks -> pen paths -> machine output.
#include <cstdio>
#include <memory>
#include <string>

#include "burin/base/atomic_file.hpp"
#include "burin/base/error.hpp"
#include "burin/gcode/dialect_writer.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/gcode/writers.hpp"
#include "burin/machine/profile.hpp"
#include "commands.hpp"
#include "pipeline.hpp"
#include "progress.hpp"

namespace burin::cli {

using namespace burin::core;   // scenes, marks, fields and the engine
using namespace burin::gcode;  // the planner and the writers
namespace {

// A dialect's job file (burin gcode, burin hpgl, one per dialect), the SVG, or the stats.
enum class OutputKind { job, svg, stats };
struct Output {
  OutputKind kind = OutputKind::job;
  Dialect dialect = Dialect::grbl;  // for kind job: the language written
};

struct OutputArgs {
  std::string scene, output, machine, passes = "auto", seeding = "neighbour";
  LayoutArgs layout;
  DrawingArgs drawing;
  bool no_optimize = false, pressure = false, quiet = false;
};

void run(Output out, const OutputArgs& a) {
  const machine::MachineDialect& wanted = machine::machine_dialect(out.dialect);
  const std::string machine_name =
      a.machine.empty() ? std::string(out.kind == OutputKind::job ? wanted.default_profile()
                                                                  : "generic-grbl-servo")
                        : a.machine;
  const MachineProfile machine = load_machine_profile(machine_name);
  const LayoutOptions layout = layout_of(a.layout);
  if (!layout.paper.empty()) machine.paper(layout.paper);  // unknown paper: fail before any work
  PlanOptions options;
  options.passes = parse_passes_option(a.passes);
  options.order = options.improve = !a.no_optimize;
  options.z_pressure = a.pressure || machine.z_pressure;
  if (options.z_pressure && !dialect_writer(machine.dialect).supports_pressure(machine))
    throw InputError(machine.source, "--pressure",
                     "Z-pressure needs a GRBL machine with pen_lift = \"z-axis\"");
  HatchOptions hatch;
  hatch.seeding = seeding_of(a.seeding);
  const Plan plan =
      plan_scene_file(a.scene, machine, options, hatch, layout, a.quiet, PictureArgs{}, a.drawing);

  if (out.kind == OutputKind::svg) {
    write_file_atomically(a.output, [&](std::ostream& os) { write_plan_svg(plan, machine, os); });
    return;
  }
  const std::vector<OutputLine> lines = write_job(plan, machine);
  if (out.kind == OutputKind::stats) {
    const PlanStats& s = plan.stats;
    const std::size_t bytes = byte_count(lines);
    std::printf("machine          %s (%s)\n", machine.name.c_str(),
                machine.dialect_part().language());
    std::printf("placement        %s\n", placement_summary(plan.placement).c_str());
    std::printf("pen paths        %zu\n", plan.paths.size());
    std::printf("pen-down length  %.1f mm\n", s.pen_down_mm);
    std::printf("pen-up travel    %.1f mm\n", s.pen_up_mm);
    // The baseline beside the result, so the saving of the ordering shows.
    if (options.order && s.greedy_pen_up_mm > 0)
      std::printf("greedy baseline  %.1f mm (nearest neighbour; ordered %.3fx of it)\n",
                  s.greedy_pen_up_mm, s.pen_up_mm / s.greedy_pen_up_mm);
    std::printf("pen lifts        %zu\n", s.pen_lifts);
    std::printf("estimated time   %s (%.1f s)\n", clock_text(s.estimated_seconds).c_str(),
                s.estimated_seconds);
    std::printf("output           %zu lines, %zu bytes (%.0f bytes per metre drawn)\n",
                lines.size(), bytes,
                s.pen_down_mm > 0 ? double(bytes) / (s.pen_down_mm / 1000) : 0.0);
    return;
  }
  if (machine.dialect != out.dialect) {
    const machine::MachineDialect& has = machine.dialect_part();
    throw InputError(machine.source, "machine.dialect",
                     std::string("burin ") + wanted.write_command() + " needs a " + wanted.key() +
                         " machine; " + machine.name + " speaks " + has.key() + " (use burin " +
                         has.write_command() + ")");
  }
  save_lines(a.output, lines);
  if (!a.quiet)
    std::fprintf(stderr, "wrote %s (%zu lines, %zu bytes)\n", a.output.c_str(), lines.size(),
                 byte_count(lines));
}

void add_one(CLI::App& app, Output out, const char* name, const char* description,
             const char* footer) {
  auto args = std::make_shared<OutputArgs>();
  CLI::App* cmd = app.add_subcommand(name, description);
  cmd->add_option("scene", args->scene, "scene file (.json, or an Inkscape .svg drawing)")
      ->required();
  if (out.kind != OutputKind::stats)
    cmd->add_option("-o,--output", args->output, "file to write (atomically; - = standard output)")
        ->required();
  cmd->add_option(
      "-m,--machine", args->machine,
      "machine profile: a name from configs/machines (e.g. generic-grbl-servo, grbl-z-axis, "
      "hp7475a, roland-dxy1300, axidraw-v3) or a .toml file");
  add_layout_options(cmd, args->layout);
  add_drawing_options(cmd, args->drawing);
  cmd->add_option("--passes", args->passes, "passes per mark: auto (from width and nib), 1, or N")
      ->default_str("auto");
  cmd->add_option("--seeding", args->seeding, "engine seeding: grid, line, neighbour")
      ->check(CLI::IsMember({"grid", "line", "neighbour"}))
      ->default_str("neighbour");
  cmd->add_flag("--no-optimize", args->no_optimize,
                "keep the engine's mark order (no path ordering)");
  const bool pressure =
      out.kind == OutputKind::stats ||
      (out.kind == OutputKind::job && dialect_writer(out.dialect).pressure_possible());
  if (pressure)
    cmd->add_flag("--pressure", args->pressure,
                  "brush pens: width -> Z depth (GRBL Z-axis machines)");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress or summary on stderr");
  cmd->footer(footer);
  cmd->callback([out, args] { run(out, *args); });
}

}  // namespace

void add_output_commands(CLI::App& app) {
  // One job-file command per dialect (burin gcode, burin hpgl), named and described by it.
  for (const Dialect d : machine::kDialects) {
    const machine::MachineDialect& md = machine::machine_dialect(d);
    add_one(app, {OutputKind::job, d}, md.write_command(), md.write_description(),
            md.write_examples());
  }
  add_one(app, {OutputKind::svg}, "svg",
          "Hatch a scene, plan pen paths, write a vpype-compatible SVG (a layer per pen)",
          "Examples:\n"
          "  burin svg configs/scenes/default.json -o plan.svg\n"
          "  burin svg scene.json -o plan.svg --machine hp7475a --passes 1\n"
          "  burin svg scene.json -o plan.svg --paper A3-landscape --center ink --rotate 90\n"
          "  vpype read plan.svg stat                                    # layers = pens");
  add_one(
      app, {OutputKind::stats}, "stats",
      "Plan a scene and report lengths, lifts, estimated time and output size",
      "Examples:\n"
      "  burin stats configs/scenes/default.json\n"
      "  burin stats scene.json --machine hp7475a --fit --margin 10\n"
      "  burin stats scene.json --machine grbl-z-axis --no-optimize   # compare with ordering off");
}

}  // namespace burin::cli
