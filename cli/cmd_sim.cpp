// burin sim (an emulated plotter on a pty) and burin preview (a picture of what a job draws).
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

#include "burin/base/error.hpp"
#include "burin/base/text_file.hpp"
#include "burin/gcode/dialect_writer.hpp"
#include "burin/gcode/writers.hpp"
#include "burin/machine/profile.hpp"
#include "burin/sim/emulator.hpp"
#include "burin/sim/interpret.hpp"
#include "burin/sim/raster.hpp"
#include "commands.hpp"
#include "pipeline.hpp"

namespace burin::cli {

using namespace burin::core;   // scenes, marks, fields and the engine
using namespace burin::gcode;  // the planner and the writers

namespace {

// The dialect whose job files end like `path` (".gcode", ".hpgl", ...), if any.
std::optional<Dialect> job_file_dialect(const std::string& path) {
  for (const Dialect d : machine::kDialects)
    for (const std::string& x : machine::machine_dialect(d).file_suffixes())
      if (path.size() >= x.size() && path.compare(path.size() - x.size(), x.size(), x) == 0)
        return d;
  return std::nullopt;
}

struct PreviewArgs {
  std::string input, output, machine;
  std::vector<int> pens;
  LayoutArgs layout;
  PictureArgs picture;
  DrawingArgs drawing;
  double px_per_mm = 10;
  bool travel = false, quiet = false;
};

void run_preview(const PreviewArgs& a) {
  const std::optional<Dialect> file_dialect = job_file_dialect(a.input);
  std::string machine_name = a.machine;
  if (machine_name.empty())
    machine_name = machine::machine_dialect(file_dialect.value_or(Dialect::grbl)).default_profile();
  const MachineProfile machine = load_machine_profile(machine_name);
  if (file_dialect && machine.dialect != *file_dialect) {
    const machine::MachineDialect& d = machine::machine_dialect(*file_dialect);
    throw InputError(a.input, "",
                     std::string(d.language()) + " needs a machine whose dialect is " + d.key() +
                         " (--machine " + d.default_profile() + ")");
  }
  std::string program;
  std::vector<int> pens = a.pens;  // the operator's, where the protocol cannot say (GRBL M0)
  if (file_dialect) {
    program = read_text_file(a.input);
  } else {
    // A scene goes the whole way: hatch, plan, write, then interpret what the machine gets.
    const Plan plan = plan_scene_file(a.input, machine, PlanOptions{}, HatchOptions{},
                                      layout_of(a.layout), a.quiet, a.picture, a.drawing);
    const std::vector<OutputLine> lines = write_job(plan, machine);
    for (const OutputLine& l : lines) program += l.text + "\n";
    if (pens.empty()) pens = machine::operator_pens(lines);
  }
  const sim::Interpretation run = sim::interpret_program(program, machine, pens);
  if (run.error_line > 0)
    throw InputError(
        a.input, "line " + std::to_string(run.error_line),
        machine.dialect_part().device_error(run.error_code) + " (" + run.error_text + ")");
  sim::Raster raster(machine, a.layout.paper, sim::RasterOptions{a.px_per_mm, a.travel});
  raster.add_moves(run.moves);
  raster.save(a.output);
  if (!a.quiet)
    std::fprintf(stderr, "burin preview: %zu moves drawn on %s -> %s\n", run.moves.size(),
                 raster.paper().name.c_str(), a.output.c_str());
}

struct SimArgs {
  std::string machine, flow;  // flow: the device's handshake, over the profile's
  sim::EmulatorOptions options;
  double exit_after_idle = 0;  // s, 0 = until a signal
  bool quiet = false;
};

void run_sim(const SimArgs& a) {
  MachineProfile machine = load_machine_profile(a.machine);
  if (const std::optional<machine::Flow> flow = machine::flow_of_name(a.flow))
    machine.flow_control = *flow;
  // Signals are taken synchronously here; the device thread inherits the blocked mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  auto emulator = sim::Emulator::start(machine, a.options);
  std::printf("%s\n", emulator->device_path().c_str());
  std::fflush(stdout);
  if (!a.quiet)
    std::fprintf(stderr, "burin sim: %s (%s) on %s%s%s\n", machine.name.c_str(),
                 machine.dialect_part().device_name(), emulator->device_path().c_str(),
                 a.options.link_path.empty() ? "" : " -> ", a.options.link_path.c_str());
  using Clock = std::chrono::steady_clock;
  auto idle_since = Clock::now();
  long last_bytes = -1;
  for (;;) {
    const timespec tick{0, 100'000'000};
    const int sig = sigtimedwait(&stop_signals, nullptr, &tick);
    if (sig > 0) break;
    const sim::EmulatorStats s = emulator->stats();
    const bool idle = emulator->wait_idle(std::chrono::milliseconds(0));
    if (!idle || s.bytes_received + s.bytes_lost != last_bytes) idle_since = Clock::now();
    last_bytes = s.bytes_received + s.bytes_lost;
    if (a.exit_after_idle > 0 &&
        std::chrono::duration<double>(Clock::now() - idle_since).count() >= a.exit_after_idle)
      break;
  }
  emulator->stop();
  const sim::EmulatorStats s = emulator->stats();
  if (!a.quiet)
    std::fprintf(stderr,
                 "burin sim: %ld lines, %ld moves, %ld bytes lost to RX overflow, %ld dropped "
                 "(--lose-byte-at), %ld planner underruns, %ld errors, %ld alarms, %ld resets\n",
                 s.lines_received, s.moves_executed, s.bytes_lost, s.bytes_dropped,
                 s.planner_underruns, s.errors_sent, s.alarms, s.resets);
}

}  // namespace

void add_sim_commands(CLI::App& app) {
  auto preview_args = std::make_shared<PreviewArgs>();
  CLI::App* preview = app.add_subcommand(
      "preview", "Draw what a scene, G-code or HPGL file puts on paper (PNG, SVG or PDF)");
  preview->add_option("input", preview_args->input, "scene (.json/.svg), .gcode or .hpgl file")
      ->required();
  preview->add_option("-o,--output", preview_args->output, "picture: .png, .svg or .pdf")
      ->required();
  preview->add_option("--machine", preview_args->machine,
                      "machine profile name or path (default generic-grbl-servo; hp7475a for "
                      ".hpgl, axidraw-v3 for .ebb)");
  add_layout_options(preview, preview_args->layout);  // a .gcode/.hpgl file: --paper only
  add_picture_options(preview, preview_args->picture);
  add_drawing_options(preview, preview_args->drawing);
  preview->add_option("--px-per-mm", preview_args->px_per_mm, "PNG resolution (default 10)")
      ->check(CLI::Range(0.1, 100.0));
  preview->add_flag("--travel", preview_args->travel, "overlay pen-up travel as dashed red lines");
  preview
      ->add_option("--pens", preview_args->pens,
                   "G-code file: the pens put in before the job and at each M0, e.g. 1,3 "
                   "(default: the profile's pens in order; a scene knows its own)")
      ->delimiter(',');
  preview->add_flag("-q,--quiet", preview_args->quiet, "no summary line");
  preview->footer(
      "A scene is hatched, planned and written as the machine's dialect, then run through the\n"
      "simulator's interpreter: the picture shows what the machine will draw.\n"
      "Examples:\n"
      "  burin preview configs/scenes/default.json -o preview.png\n"
      "  burin preview drawing.svg -o placed.png --paper A3 --fit --margin 20  # the layout\n"
      "  burin preview photo.jpg -o photo.png --px-per-mm 3 --tone-direction image\n"
      "  burin preview logo.svg -o logo.png --auto        # any drawing: fills and strokes\n"
      "  burin preview job.gcode -o job.svg --machine grbl-z-axis --travel\n"
      "  burin preview job.hpgl -o job.pdf --machine hp7475a --paper A4");
  preview->callback([preview_args] { run_preview(*preview_args); });

  auto sim_args = std::make_shared<SimArgs>();
  CLI::App* simc = app.add_subcommand(
      "sim", "Emulate a plotter (GRBL 1.1h or HP 7475A) on a virtual serial port");
  simc->add_option("--machine", sim_args->machine, "machine profile name or path")->required();
  sim::EmulatorOptions& o = sim_args->options;
  simc->add_option("--link", o.link_path, "make this symlink to the device (e.g. /tmp/plotter)");
  simc->add_option("--baud", o.baud, "pace bytes at baud/10 per second each way (0 = unpaced)")
      ->check(CLI::Range(0L, 4000000L));
  simc->add_option("--speed", o.speed, "motion at F x real time (0 = instant, default 1)")
      ->check(CLI::Range(0.0, 1e6));
  simc->add_option("--png", o.png_path, "on exit: picture of what was drawn (.png/.svg/.pdf)");
  simc->add_option("--log", o.log_path, "on exit: executed-move log (docs/simulator.md)");
  simc->add_option("--paper", o.paper, "paper name from the profile");
  simc->add_option("--px-per-mm", o.px_per_mm, "picture resolution (default 10)")
      ->check(CLI::Range(0.1, 100.0));
  simc->add_flag("--travel", o.show_travel, "overlay pen-up travel in the picture");
  simc->add_option("--pens", o.operator_pens,
                   "GRBL: the pens the operator puts in before the job and at each M0, e.g. "
                   "1,3 (default: the profile's pens in order)")
      ->delimiter(',');
  simc->add_option("--drop-after", o.faults.drop_after, "close the link after N lines");
  simc->add_option("--error-at", o.faults.error_at, "answer line N with an error");
  simc->add_option("--error-code", o.faults.error_code, "GRBL error number for --error-at (20)");
  simc->add_option("--alarm-at", o.faults.alarm_at, "raise an alarm at line N (GRBL)");
  simc->add_option("--alarm-code", o.faults.alarm_code, "GRBL alarm number for --alarm-at (1)");
  simc->add_option("--reset-at", o.faults.reset_at, "device resets (power glitch) at line N");
  simc->add_option("--garble-at", o.faults.garble_at, "corrupt the answer to line N");
  simc->add_option("--lose-byte-at", o.faults.lose_byte_at,
                   "silently drop the N-th byte bound for the RX buffer (overrun, line noise)")
      ->check(CLI::Range(0L, 1L << 40));
  simc->add_option("--button-at", o.faults.button_at,
                   "EBB: the PRG button is pressed SECONDS after the start (QG bit 5)")
      ->check(CLI::Range(0.0, 1e6));
  simc->add_option("--power-loss-at", o.faults.power_loss_at,
                   "EBB: the motor power fails SECONDS after the start (QG bit 6)")
      ->check(CLI::Range(0.0, 1e6));
  simc->add_option("--flow", sim_args->flow,
                   "HPGL: the plotter's handshake over the profile's: none, xon-xoff, rts-cts")
      ->check(CLI::IsMember({"none", "xon-xoff", "rts-cts"}));
  simc->add_option("--latency", o.faults.latency_ms, "every answer leaves MS milliseconds late")
      ->check(CLI::Range(0, 60000));
  simc->add_option("--exit-after-idle", sim_args->exit_after_idle,
                   "exit after SECONDS with nothing received or moving (0 = run until a signal)");
  simc->add_flag("-q,--quiet", sim_args->quiet, "no messages on stderr");
  simc->footer(
      "Prints the device path (first line of stdout), then runs until SIGINT/SIGTERM and\n"
      "writes the --png and --log files. Line numbers count received lines, from 1; byte\n"
      "numbers (--lose-byte-at) count bytes bound for the RX buffer, from 1 (realtime\n"
      "commands and ESC . instructions not counted).\n"
      "Examples:\n"
      "  burin sim --machine generic-grbl-servo --link /tmp/plotter --png drawn.png\n"
      "  burin sim --machine hp7475a --baud 9600 --log moves.log\n"
      "  burin sim --machine generic-grbl-servo --speed 0 --error-at 12 --exit-after-idle 2\n"
      "  burin sim --machine generic-grbl-servo --speed 0 --lose-byte-at 500   # one byte lost\n"
      "  burin sim --machine roland-dxy1300 --flow xon-xoff --link /tmp/plotter\n"
      "  burin sim --machine axidraw-v3 --link /tmp/axidraw --button-at 5   # PRG pressed");
  simc->callback([sim_args] { run_sim(*sim_args); });
}

}  // namespace burin::cli
