// burin watch SCENE|SVG -o preview.png|svg: re-hatches and redraws the preview on every save.
// inotify on the scene's folder (editors often save by writing a new file and renaming it over
// the old one, which a watch on the file itself would lose); no polling. A save that does not
// load (half written, invalid) prints the error and keeps the last good preview.
#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "burin/base/error.hpp"
#include "burin/core/hatch.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/gcode/placement.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/sim/raster.hpp"
#include "commands.hpp"
#include "pipeline.hpp"

namespace burin::cli {

using namespace burin::core;   // scenes, marks, fields and the engine
using namespace burin::gcode;  // the planner and the writers

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct WatchArgs {
  std::string scene, output, machine = "generic-grbl-servo", paper;
  double px_per_mm = 4;  // PNG resolution: enough to judge hatching, cheap to encode
  int count = 0;         // exit after this many updates (0 = until interrupted)
  double idle_exit = 0;  // s without a save after which to exit (0 = never)
  bool quiet = false;
  DrawingArgs drawing;
};

// One inotify watch on the scene's folder, filtered to the scene's file name.
class FolderWatch {
 public:
  explicit FolderWatch(const std::string& file)
      : name_(fs::path(file).filename().string()), fd_(inotify_init1(IN_CLOEXEC | IN_NONBLOCK)) {
    if (fd_ < 0) throw std::runtime_error(std::string("inotify: ") + std::strerror(errno));
    std::string folder = fs::path(file).parent_path().string();
    if (folder.empty()) folder = ".";
    // CLOSE_WRITE: a writer finished; MOVED_TO: a file renamed over the scene (atomic save).
    if (inotify_add_watch(fd_, folder.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO) < 0) {
      const int e = errno;
      ::close(fd_);
      throw InputError(folder, "", std::string("cannot watch this folder: ") + std::strerror(e));
    }
  }
  ~FolderWatch() { ::close(fd_); }
  FolderWatch(const FolderWatch&) = delete;
  FolderWatch& operator=(const FolderWatch&) = delete;

  // Blocks until the scene file is saved (true) or timeout_ms passes (false; -1 = no limit).
  // Events already queued are drained, so a burst of writes gives one update.
  bool wait_for_save(int timeout_ms) {
    for (;;) {
      pollfd p{fd_, POLLIN, 0};
      const int r = ::poll(&p, 1, timeout_ms);
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
      if (r == 0) return false;
      if (drain()) return true;
    }
  }

 private:
  bool drain() {
    alignas(inotify_event) char buf[16 * 1024];
    bool ours = false;
    for (;;) {
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return ours;  // EAGAIN: queue empty
      for (ssize_t at = 0; at < n;) {
        const auto* ev = reinterpret_cast<const inotify_event*>(buf + at);
        if (ev->len > 0 && name_ == ev->name) ours = true;
        at += ssize_t(sizeof(inotify_event) + ev->len);
      }
    }
  }
  std::string name_;
  int fd_;
};

// This process's CPU time: on a busy machine the wall time also counts the wait for a core.
double cpu_ms() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

struct Update {
  std::size_t marks = 0, paths = 0;
};

// Load, hatch, plan for the picture only (no ordering: it changes no pixel), draw, save
// atomically. Throws on bad input; the old preview stays untouched then.
Update render_preview(const WatchArgs& a, const MachineProfile& machine) {
  const Scene scene = load_drawing(a.scene, a.drawing, machine, a.quiet);
  std::vector<Mark> marks = hatch_scene(scene, HatchOptions{});
  use_known_pens(marks, machine);
  PlanOptions plan_options;
  plan_options.order = false;
  plan_options.improve = false;
  // The one placement every output uses (docs/layout.md): the drawing as it will be plotted.
  LayoutOptions layout;
  layout.paper = a.paper;
  const Placement placement =
      place_drawing(machine, layout, {scene.canvas_width, scene.canvas_height}, ink_box(marks));
  const Plan plan = plan_marks(marks, machine, plan_options, placement);
  sim::RasterOptions picture{a.px_per_mm, false};
  picture.fast_png_level = 1;  // the preview is redrawn on every save: speed over file size
  const sim::Raster raster = sim::render_plan(plan, machine, plan.placement.paper.name, picture);
  raster.save(a.output);
  return {marks.size(), plan.paths.size()};
}

void run_watch(const WatchArgs& a) {
  const std::string ext = fs::path(a.output).extension().string();
  if (ext != ".png" && ext != ".svg")
    throw InputError(a.output, "", "preview must end in .png or .svg");
  const MachineProfile machine = load_machine_profile(a.machine);
  if (!a.paper.empty()) machine.paper(a.paper);  // unknown paper: fail before watching
  FolderWatch watch(a.scene);                    // before the first render, so no save is missed
  if (!a.quiet)
    std::fprintf(stderr, "burin watch: %s -> %s (Ctrl-C stops)\n", a.scene.c_str(),
                 a.output.c_str());
  const int timeout_ms = a.idle_exit > 0 ? int(a.idle_exit * 1000) : -1;
  bool first = true;
  for (int updates = 0; a.count == 0 || updates < a.count; ++updates) {
    if (!first && !watch.wait_for_save(timeout_ms)) {
      if (!a.quiet) std::fprintf(stderr, "burin watch: no save for %g s, stopping\n", a.idle_exit);
      return;
    }
    first = false;
    const auto start = Clock::now();
    const double cpu_start = cpu_ms();
    try {
      const Update u = render_preview(a, machine);
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      std::printf("update %d: %.1f ms (cpu %.1f ms), %zu marks, %zu pen paths -> %s\n", updates + 1,
                  ms, cpu_ms() - cpu_start, u.marks, u.paths, a.output.c_str());
    } catch (const std::runtime_error& e) {  // InputError included; bad_alloc ends the command
      std::printf("update %d: failed, preview kept\n", updates + 1);
      std::fprintf(stderr, "burin watch: error: %s\n", e.what());
    }
    std::fflush(stdout);
  }
}

}  // namespace

void add_watch_command(CLI::App& app) {
  auto a = std::make_shared<WatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "watch", "Redraw a preview of a scene or Inkscape SVG every time it is saved");
  cmd->add_option("SCENE", a->scene, "scene file (.json) or Inkscape drawing (.svg)")->required();
  cmd->add_option("-o,--output", a->output, "preview picture: .png or .svg (written atomically)")
      ->required();
  cmd->add_option("--machine", a->machine, "machine profile name or path: pens, nib widths, paper")
      ->capture_default_str();
  cmd->add_option("--paper", a->paper, "paper name from the profile");
  add_drawing_options(cmd, a->drawing);
  cmd->add_option("--px-per-mm", a->px_per_mm, "PNG resolution")
      ->check(CLI::Range(0.5, 40.0))
      ->capture_default_str();
  cmd->add_option("--count", a->count, "stop after N updates, the first included (0 = never)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--idle-exit", a->idle_exit, "stop after S seconds without a save (0 = never)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("-q,--quiet", a->quiet, "only the per-update lines and errors");
  cmd->footer(
      "Examples:\n"
      "  burin watch configs/scenes/default.json -o preview.png   # open preview.png in a viewer\n"
      "  burin watch drawing.svg -o preview.svg --machine hp7475a\n"
      "  burin watch logo.svg -o preview.png --auto   # any drawing: fills by tone, strokes\n"
      "Prints one line per save on stdout: \"update N: T ms (cpu C ms), ...\" (T: from the save\n"
      "being seen to the preview written; C: the CPU time of it). A save that fails to load\n"
      "prints the error on stderr, keeps the last good preview and waits for the next save.");
  cmd->callback([a] { run_watch(*a); });
}

}  // namespace burin::cli
