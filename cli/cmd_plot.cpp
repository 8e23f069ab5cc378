// burin plot (the main job: hatch -> plan -> write -> stream, to a serial plotter or the
// built-in simulator) and burin ports (serial ports with USB ids). docs/streaming.md.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "burin/base/error.hpp"
#include "burin/base/file_identity.hpp"
#include "burin/gcode/dialect_writer.hpp"
#include "burin/gcode/writers.hpp"
#include "burin/machine/profile.hpp"
#include "burin/plotter/control.hpp"
#include "burin/plotter/dialect_streamer.hpp"
#include "burin/plotter/journal.hpp"
#include "burin/plotter/port.hpp"
#include "burin/sim/emulator.hpp"
#include "commands.hpp"
#include "pen_change.hpp"
#include "pipeline.hpp"
#include "progress.hpp"

namespace burin::cli {

using namespace burin::core;   // scenes, marks, fields and the engine
using namespace burin::gcode;  // the planner and the writers

namespace {

namespace bp = burin::plotter;
namespace fs = std::filesystem;

struct PlotArgs {
  std::string scene, machine = "generic-grbl-servo", port, protocol = "counting", on_error = "stop",
                     flow, output, preview, journal, sim_log;
  int baud = 0;       // 0 = the profile's
  int rx_buffer = 0;  // GRBL: bytes in flight at most; 0 = the profile's rx_budget, else $I - 1
  double stall_timeout = 0;     // s: device answers but consumes nothing; 0 = 2 (GRBL), 5 (HPGL)
  double sim_speed = 0;         // built-in simulator: motion at F x real time, 0 = instant
  double path_tolerance = 0.5;  // GRBL: mm a status position may be off the held path
  int status_period = 250;      // GRBL: ms between '?' polls
  double pause_limit = 3600;    // s a pen change may wait for the user; 0 = no limit
  bool dry_run = false, resume = false, verbose = false, quiet = false, unlock = false;
  CLI::Option* port_option = nullptr;  // given empty: a mistake, not "the built-in simulator"
  LayoutArgs layout;
  PictureArgs picture;
  DrawingArgs drawing;
};

std::string default_path(const PlotArgs& a, const char* extension) {
  return "out/" + fs::path(a.scene).stem().string() + extension;
}

std::string journal_path(const PlotArgs& a) {
  if (!a.journal.empty()) return a.journal;
  if (!a.output.empty()) return a.output + ".journal";
  return default_path(a, ".journal");
}

void ensure_parent(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) fs::create_directories(parent, ec);
}

// The port's handshake: --flow over the profile's; "esc-b" (HPGL polling) is a plain line.
machine::Flow port_flow(const PlotArgs& a, const MachineProfile& m) {
  if (a.flow.empty()) return m.flow_control;
  return machine::flow_of_name(a.flow).value_or(machine::Flow::none);
}

int exit_code(bp::StreamStatus s) {
  switch (s) {
    case bp::StreamStatus::ok:
      return 0;
    case bp::StreamStatus::device_error:
    case bp::StreamStatus::alarm:
    case bp::StreamStatus::device_reset:
    case bp::StreamStatus::garbled_reply:
      return kExitDeviceError;
    case bp::StreamStatus::aborted:
      return kExitAborted;
    default:
      return kExitDevice;
  }
}

// The journal was written for these very lines and says the job is complete.
bool journal_complete(const std::string& journal, const std::vector<OutputLine>& lines) {
  bp::JournalState state;
  std::string message;
  return bp::read_journal(journal, &state, &message) && state.complete() &&
         state.hash == bp::job_hash(lines) && state.lines == lines.size();
}

// Where a resumed job starts, from the journal; checks it was written for this very job.
std::size_t resume_point(const PlotArgs& a, const MachineProfile& m,
                         const std::vector<OutputLine>& lines, const std::string& journal) {
  bp::JournalState state;
  std::string message;
  if (!bp::read_journal(journal, &state, &message)) throw std::runtime_error(message);
  if (state.hash != bp::job_hash(lines) || state.lines != lines.size())
    throw InputError(journal, "",
                     "this journal was written for a different job (" +
                         std::to_string(state.lines) +
                         " lines); run the same scene, machine and "
                         "options, or plot again without --resume");
  if (state.complete()) return lines.size();
  const std::size_t first = bp::dialect_streamer(m.dialect).resume_line(lines, state.certain);
  if (!a.quiet) {
    std::size_t marks_done = 0;
    int last = -1;
    for (std::size_t i = 0; i < first; ++i)
      if (lines[i].mark >= 0 && lines[i].mark != last) ++marks_done, last = lines[i].mark;
    std::fprintf(stderr,
                 "resuming from %s: %zu of %zu lines acknowledged, %zu certainly drawn; "
                 "restarting at line %zu (%zu marks finished)\n",
                 journal.c_str(), state.acked, lines.size(), state.certain, first + 1, marks_done);
  }
  return first;
}

void print_dry_run(const PlotArgs& a, const MachineProfile& m, const Plan& plan,
                   const std::vector<OutputLine>& lines) {
  const std::size_t bytes = byte_count(lines);
  const int baud = a.baud > 0 ? a.baud : m.baud;
  std::printf(
      "dry run: %s on %s: %zu pen paths, %zu lines, %zu bytes\n"
      "  pen-down %.1f mm, pen-up %.1f mm, %zu lifts\n"
      "  estimated plot time %s; the link needs %s at %d baud\n",
      a.scene.c_str(), m.name.c_str(), plan.paths.size(), lines.size(), bytes,
      plan.stats.pen_down_mm, plan.stats.pen_up_mm, plan.stats.pen_lifts,
      clock_text(plan.stats.estimated_seconds).c_str(),
      clock_text(double(bytes) * 10.0 / baud).c_str(), baud);
}

bp::StreamReport stream_job(const PlotArgs& a, const MachineProfile& m, bp::Port& port,
                            const std::vector<OutputLine>& lines, std::size_t first,
                            const std::string& journal_file, const std::vector<std::string>& pens) {
  bp::JournalWriter journal;
  std::string message;
  ensure_parent(journal_file);
  if (!journal.open(journal_file, a.scene, lines, first, a.resume, &message))
    throw std::runtime_error(message);
  bp::JobControl control(true);
  Progress progress("lines", lines.size(), a.quiet);
  if (control.keyboard() && !a.quiet)
    std::fprintf(stderr, "keys: space = pause/resume, q = abort (hold, reset, pen up)\n");
  bp::StreamHooks hooks;
  std::size_t shown = first;
  hooks.on_progress = [&](std::size_t acked, std::size_t certain) {
    journal.record(acked, certain);
    if (acked != shown) progress.update(shown = acked);
  };
  std::size_t changes_done = 0;  // behind a resumed job's start
  // Program pauses (GRBL's M0), or where the protocol has none (EBB) the pen's number changing.
  std::size_t pauses = 0, pen_switches = 0;
  for (std::size_t i = 0; i < first; ++i) {
    pauses += lines[i].meaning.pause;
    pen_switches += i > 0 && lines[i].meaning.pen != lines[i - 1].meaning.pen;
  }
  changes_done = std::max(pauses, pen_switches);
  PenChangeWait pen_change(pens, changes_done, a.pause_limit, control.keyboard());
  hooks.on_program_pause = [&] { pen_change.paused(); };
  hooks.poll_control = [&] { return pen_change.filter(control.poll()); };
  if (a.verbose)
    hooks.on_log = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };

  bp::StreamSettings settings;
  settings.first_line = first;
  settings.flow = port_flow(a, m);
  if (a.stall_timeout > 0) settings.stall_ms = static_cast<int>(a.stall_timeout * 1000);
  settings.send_response = a.protocol == "simple";
  settings.skip_errors = a.on_error == "continue";
  settings.rx_budget = a.rx_buffer;
  settings.path_tolerance_mm = a.path_tolerance;
  settings.status_period_ms = a.status_period;
  settings.unlock = a.unlock;
  const bp::StreamReport report =
      bp::dialect_streamer(m.dialect).stream(port, lines, m, settings, hooks);
  progress.finish();
  journal.close(report.status == bp::StreamStatus::ok
                    ? "complete"
                    : std::to_string(static_cast<int>(report.status)),
                report.lines_acked, report.lines_certain);
  return report;
}

bp::OpenResult open_device(const PlotArgs& a, const MachineProfile& m, const std::string& path) {
  bp::PortSettings s;
  s.path = path;
  s.baud = a.baud > 0 ? a.baud : m.baud;
  s.flow = port_flow(a, m);
  bp::OpenResult r = bp::open_port(s);
  if (r.status != bp::PortStatus::ok) {
    std::fprintf(stderr, "burin: error: %s: %s\n", bp::port_status_description(r.status),
                 r.message.c_str());
    throw CliExit{kExitDevice};
  }
  if (a.verbose) std::fprintf(stderr, "%s, %d baud\n", r.note.c_str(), s.baud);
  return r;
}

void run_plot(const PlotArgs& a) {
  if (a.protocol != "counting" && a.protocol != "simple")
    throw InputError("", "--protocol", "expected counting or simple, got \"" + a.protocol + "\"");
  if (a.on_error != "stop" && a.on_error != "continue")
    throw InputError("", "--on-error", "expected stop or continue, got \"" + a.on_error + "\"");
  if (!a.flow.empty() && a.flow != "none" && a.flow != "xon-xoff" && a.flow != "rts-cts" &&
      a.flow != "esc-b")
    throw InputError("", "--flow",
                     "expected none, xon-xoff, rts-cts or esc-b, got \"" + a.flow + "\"");
  if (a.port_option && a.port_option->count() > 0 && a.port.empty())
    throw InputError("", "--port",
                     "an empty device path; leave --port out to plot on the built-in simulator");
  const MachineProfile machine = load_machine_profile(a.machine);
  if (a.unlock && machine.dialect != Dialect::grbl)
    throw InputError(machine.source, "--unlock",
                     "$X unlocks GRBL devices; " + machine.name + " is not one");
  const LayoutOptions layout = layout_of(a.layout);
  if (!layout.paper.empty()) machine.paper(layout.paper);  // unknown paper: fail before any work
  const std::string journal = journal_path(a);
  refuse_overwriting_input(journal);  // appended to: never onto the scene or the profile
  const Plan plan = plan_scene_file(a.scene, machine, PlanOptions{}, HatchOptions{}, layout,
                                    a.quiet, a.picture, a.drawing);
  std::vector<OutputLine> lines = write_job(plan, machine);
  if (a.dry_run) return print_dry_run(a, machine, plan, lines);
  auto save_output = [&] {
    if (a.output.empty()) return;
    ensure_parent(a.output);
    save_lines(a.output, lines);
  };
  if (a.resume && journal_complete(journal, lines)) {  // no device needed
    save_output();
    if (!a.quiet)
      std::fprintf(stderr, "nothing to resume: %s says the job is complete\n", journal.c_str());
    return;
  }

  // Without --port: the built-in simulator on a pty, driven exactly like a real device.
  std::unique_ptr<sim::Emulator> emulator;
  std::string preview = a.preview;
  if (a.port.empty()) {
    if (preview.empty()) preview = default_path(a, ".png");
    ensure_parent(preview);
    sim::EmulatorOptions o;
    o.baud = a.baud;
    o.speed = a.sim_speed;
    o.png_path = preview;
    o.log_path = a.sim_log;
    o.paper = plan.placement.paper.name;
    // The operator loads the pens the job asks for, where the protocol cannot say (GRBL: M0).
    o.operator_pens = machine::operator_pens(lines);
    // The simulated plotter is set to the handshake the host uses, as a user sets the real one.
    MachineProfile device = machine;
    device.flow_control = port_flow(a, machine);
    emulator = sim::Emulator::start(device, o);
    if (a.verbose)
      std::fprintf(stderr, "built-in simulator: %s on %s, motion speed %s\n", machine.name.c_str(),
                   emulator->device_path().c_str(),
                   a.sim_speed == 0 ? "instant" : (std::to_string(a.sim_speed) + "x").c_str());
  }
  bp::OpenResult port = open_device(a, machine, a.port.empty() ? emulator->device_path() : a.port);
  auto finish = [&] {
    port.port->close();
    if (emulator) {
      emulator->wait_idle(std::chrono::seconds(10));
      emulator->stop();  // writes the preview PNG (and the move log)
    }
  };
  // The job as this device takes it (EBB: the firmware's move syntax); the job file, the
  // journal and --resume all see these lines.
  MachineProfile target = machine;
  std::string note;
  if (bp::dialect_streamer(machine.dialect).for_device(*port.port, target, &note)) {
    lines = write_job(plan, target);
    if (!a.quiet && !note.empty()) std::fprintf(stderr, "%s\n", note.c_str());
  }
  save_output();
  const std::size_t first = a.resume ? resume_point(a, target, lines, journal) : 0;
  if (first >= lines.size()) {
    finish();
    if (!a.quiet)
      std::fprintf(stderr, "nothing to resume: %s says the job is complete\n", journal.c_str());
    return;
  }
  const bp::StreamReport report =
      stream_job(a, target, *port.port, lines, first, journal, pen_changes(plan, target));
  finish();
  if (report.status != bp::StreamStatus::ok) {
    std::fprintf(stderr, "burin: error: %s: %s\n", bp::stream_status_description(report.status),
                 report.message.c_str());
    std::fprintf(stderr,
                 "journal: %s (%zu of %zu lines certainly drawn); continue with the same "
                 "command and --resume\n",
                 journal.c_str(), report.lines_certain, lines.size());
    throw CliExit{exit_code(report.status)};
  }
  if (!a.quiet) {
    std::fprintf(stderr, "plotted %s: %zu lines, %zu bytes in %.2f s (%.0f bytes/s)%s%s\n",
                 a.scene.c_str(), lines.size() - first, report.bytes_sent, report.seconds,
                 report.seconds > 0 ? double(report.bytes_sent) / report.seconds : 0.0,
                 emulator ? "; preview " : "", emulator ? preview.c_str() : "");
    if (report.errors_skipped)
      std::fprintf(stderr, "warning: %zu lines were rejected by the device and skipped\n",
                   report.errors_skipped);
  }
}

void run_ports() {
  std::vector<bp::PortInfo> ports;
  std::string message;
  if (bp::list_ports(&ports, &message) != bp::PortStatus::ok) throw std::runtime_error(message);
  for (const bp::PortInfo& p : ports) {
    std::printf("%s  %s", p.path.c_str(), p.transport.c_str());
    if (p.usb_vid >= 0) std::printf("  %04x:%04x", p.usb_vid, p.usb_pid);
    std::printf("  %s\n", p.description.empty() ? "(no description)" : p.description.c_str());
    for (const std::string& id : p.by_id) std::printf("    %s\n", id.c_str());
  }
  if (ports.empty()) std::fprintf(stderr, "no serial ports found\n");
}

}  // namespace

void add_plot_commands(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* plot = app.add_subcommand(
      "plot", "hatch, plan and plot a scene: on a serial plotter, or on the built-in simulator");
  plot->add_option("scene", a->scene,
                   "scene file (.json or Inkscape .svg), or a picture (.png/.jpg) hatched by its "
                   "tone onto the paper (docs/tone.md)")
      ->required();
  plot->add_option("--machine", a->machine,
                   "machine profile name or path (default generic-grbl-servo)");
  a->port_option = plot->add_option(
      "--port", a->port,
      "serial device (/dev/ttyUSB0, /dev/serial/by-id/..., a pty); none = built-in "
      "simulator");
  plot->add_option("--baud", a->baud, "baud rate (default: the profile's)")
      ->check(CLI::Range(50, 10000000));
  add_layout_options(plot, a->layout);
  add_picture_options(plot, a->picture);
  add_drawing_options(plot, a->drawing);
  plot->add_option("--protocol", a->protocol,
                   "GRBL: counting (character counting, default) or simple (send-response)");
  plot->add_option("--on-error", a->on_error, "GRBL error:N: stop (default) or continue");
  plot->add_option("--rx-buffer", a->rx_buffer,
                   "GRBL: bytes kept in flight at most (default: profile rx_budget, else the RX "
                   "size $I reports minus 1)")
      ->check(CLI::Range(1, 1 << 20));
  plot->add_option("--stall-timeout", a->stall_timeout,
                   "seconds the device may answer polls without consuming outstanding lines "
                   "(default 2 GRBL, 5 HPGL, 30 EBB)")
      ->check(CLI::Range(0.1, 3600.0));
  plot->add_option("--path-tolerance", a->path_tolerance,
                   "GRBL: stop when a status position is this many mm off the path of the lines "
                   "the device holds (a corrupted line; default 0.5, 0 = off)")
      ->check(CLI::Range(0.0, 1000.0));
  plot->add_option("--status-period", a->status_period,
                   "GRBL: ms between status polls (default 250; GRBL asks for >= 200 on a real "
                   "board, a sped-up simulator takes shorter)")
      ->check(CLI::Range(10, 5000));
  plot->add_option("--flow", a->flow,
                   "override the profile: none, xon-xoff, rts-cts, or esc-b (HPGL polling)");
  plot->add_flag("--dry-run", a->dry_run, "plan and estimate only; nothing is sent");
  plot->add_option("-o,--output", a->output, "also keep the G-code / HPGL in FILE (atomic)");
  plot->add_option("--preview", a->preview,
                   "built-in simulator: picture of what it drew (default out/<scene>.png)");
  plot->add_flag("--resume", a->resume,
                 "continue an interrupted job at the first mark not certainly drawn");
  plot->add_flag("--unlock", a->unlock,
                 "GRBL: if the device is in alarm lock after its reset, send $X (unlock) and "
                 "go on; check the machine first");
  plot->add_option("--journal", a->journal,
                   "job journal (default <output>.journal, or out/<scene>.journal)");
  plot->add_option("--pause-limit", a->pause_limit,
                   "seconds a pen change waits for the user before burin stops the job "
                   "(default 3600; 0 = no limit)")
      ->check(CLI::Range(0.0, 1e6));
  plot->add_option("--sim-speed", a->sim_speed,
                   "built-in simulator: motion at F x real time (default 0 = instant)");
  plot->add_option("--sim-log", a->sim_log, "built-in simulator: executed-move log file");
  plot->add_flag("-v,--verbose", a->verbose, "port backend, device banner and messages");
  plot->add_flag("-q,--quiet", a->quiet, "no progress or summary");
  plot->footer(
      "Examples:\n"
      "  burin plot configs/scenes/default.json             # built-in simulator -> "
      "out/default.png\n"
      "  burin plot scene.json --dry-run                     # plan and time estimate only\n"
      "  burin plot drawing.svg --paper A4 --center           # turned to fit, centred\n"
      "  burin plot photo.jpg --tone-drive both              # a picture by its tone\n"
      "  burin plot any-drawing.svg --auto --angle 30         # fills hatched by tone, strokes\n"
      "  burin plot scene.json --machine roland-dxy1300 --fit --margin 10\n"
      "  burin plot scene.json --port /dev/ttyUSB0 -o job.gcode\n"
      "  burin plot scene.json --port /dev/ttyUSB0 -o job.gcode --resume   # after a failure\n"
      "  burin plot scene.json --port /dev/ttyUSB0 -o job.gcode --resume --unlock  # after an "
      "alarm\n"
      "  burin plot scene.json --machine hp7475a --port /dev/ttyUSB0 --flow esc-b\n"
      "  burin plot scene.json --port /dev/ttyUSB0 --rx-buffer 120 --stall-timeout 3\n"
      "While plotting: space pauses (feed hold) and resumes, q or Ctrl-C aborts (hold, soft\n"
      "reset, pen up). Without a terminal: SIGINT/SIGTERM abort, SIGTSTP or SIGUSR1 pause,\n"
      "SIGCONT or SIGUSR2 resume. At a pen change (M0) burin prints \"pen change: load pen N\n"
      "(NAME) ...\" and waits for space or SIGUSR2, at most --pause-limit seconds.\n"
      "Exit codes: 0 done, 1 bad input, 3 link failure or stall (lines never acknowledged: bytes\n"
      "lost) or a position off the job's path (a corrupted line), 4 device error or alarm, 130\n"
      "aborted. The journal records acknowledged lines and their marks.");
  plot->callback([a] { run_plot(*a); });

  CLI::App* ports = app.add_subcommand("ports", "list serial ports with description and USB ids");
  ports->footer(
      "Examples:\n"
      "  burin ports    # path, transport, USB VID:PID, description, /dev/serial/by-id links\n"
      "Use a by-id link with --port: it survives re-plugging, unlike /dev/ttyUSB0.");
  ports->callback([] { run_ports(); });
}

}  // namespace burin::cli
