// burin pack SCENE -o job.bin and burin unpack REPLY --job job.bin -o marks.json: the host ends
// of the firmware's wire (docs/firmware.md). scripts/mcu.sh runs them around QEMU.
#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>

#include "burin/base/atomic_file.hpp"
#include "burin/base/error.hpp"
#include "burin/base/text_file.hpp"
#include "burin/core/job_writer.hpp"
#include "burin/core/marks_io.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/core/wire_decode.hpp"
#include "burin/gcode/placement.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/gcode/writers.hpp"
#include "burin/machine/machine_map.hpp"
#include "burin/machine/profile.hpp"
#include "commands.hpp"
#include "pipeline.hpp"

namespace burin::cli {

using namespace burin::core;   // scenes, marks, fields and the engine
using namespace burin::gcode;  // the planner and the writers

namespace {
constexpr std::size_t kMaxBinaryBytes = std::size_t(256) << 20;  // a job or reply, bytes

struct PackArgs {
  std::string scene, output, seeding = "neighbour";
  double step = 0;  // mm; 0 = each shape's own
  bool gcode = false, quiet = false;
  std::string machine = "generic-grbl-servo", passes = "auto";
  LayoutArgs layout;
  std::uint32_t gcode_points = 0;  // pass buffer capacity, points; 0 = the longest mark's
};

struct UnpackArgs {
  std::string reply, job, output, gcode_out;
  int icount_shift = -1;  // QEMU -icount shift the reply was produced with; -1 = not known
};

std::vector<std::uint8_t> read_binary(const std::string& path) {
  const std::string bytes = read_text_file(path);  // refuses FIFOs and devices, notes the input
  if (bytes.size() > kMaxBinaryBytes) throw InputError(path, "", "at most 256 MiB");
  return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

// The 2 x 3 affine map through f's images of (0, 0), (1, 0), (0, 1); f must be affine (checked
// at a fourth point, 1e-9 mm).
template <class F>
void affine_of(F f, double* a, const std::string& what) {
  const Vec2 o = f(Vec2{0, 0}), ex = f(Vec2{1, 0}) - o, ey = f(Vec2{0, 1}) - o;
  const double m[6] = {ex.x, ey.x, ex.y, ey.y, o.x, o.y};
  std::copy(m, m + 6, a);
  const Vec2 probe{123.25, -71.5};
  if (distance(apply_affine(a, probe), f(probe)) > 1e-9)
    throw std::runtime_error(what + " is not affine");
}

// What `burin gcode` would plan, reduced to what the co-processor needs: nib, feeds, the
// placement and machine map as affine maps, the profile's fixed lines.
struct GcodeSection {
  JobGcode numbers;
  GrblFixedLines lines;
};
GcodeSection gcode_section(const PackArgs& args, const Scene& scene, const HatchOptions& hatch) {
  const MachineProfile machine = load_machine_profile(args.machine);
  if (machine.dialect != Dialect::grbl)
    throw InputError(machine.source, "machine.dialect", "a GRBL profile for --gcode");
  const std::vector<Mark> marks = hatch_with_progress(scene, hatch, args.quiet);
  if (marks.empty()) throw InputError(args.scene, "", "a scene with marks for --gcode");
  std::size_t longest = 0;
  for (const Mark& m : marks) {
    if (m.pen != marks.front().pen)
      throw InputError(args.scene, "", "one pen for --gcode (the co-processor has one nib)");
    longest = std::max(longest, m.points.size());
  }
  const Placement placement = place_drawing(
      machine, layout_of(args.layout), {scene.canvas_width, scene.canvas_height}, ink_box(marks));
  PlanOptions plan_options;
  plan_options.passes = parse_passes_option(args.passes);
  if (!args.quiet) std::fprintf(stderr, "%s\n", placement_summary(placement).c_str());
  // The plan `burin gcode` would write: its fit check refuses what would not fit the sheet.
  const Plan plan = plan_marks(marks, machine, plan_options, placement);
  GcodeSection out;
  out.lines = grbl_fixed_lines(plan, machine);
  JobGcode& g = out.numbers;
  g.nib_width = machine.pen(marks.front().pen).nib_width;
  g.draw_feed = machine.draw_feed;
  g.travel_feed = machine.travel_feed;
  affine_of([&](Vec2 v) { return placement.apply(v); }, g.place, "the placement");
  g.width_scale = placement.scale;
  const PaperProfile paper = effective_placement(plan.placement, machine).paper;
  affine_of([&](Vec2 v) { return to_machine(v, machine, paper); }, g.machine,
            "the machine map of " + machine.name);
  g.passes_option = plan_options.passes;
  g.decimals = static_cast<std::uint32_t>(std::clamp(machine.decimals, 0, 6));
  g.rapid_travel = machine.rapid_travel ? 1 : 0;
  g.mark_points = args.gcode_points > 0
                      ? args.gcode_points
                      : static_cast<std::uint32_t>(std::max<std::size_t>(1, longest));
  return out;
}

void run_pack(const PackArgs& args) {
  const Scene scene = load_scene(args.scene);
  HatchOptions options;
  options.seeding = seeding_of(args.seeding);
  options.step = args.step;
  std::vector<std::uint8_t> job;
  if (args.gcode) {
    GcodeSection section = gcode_section(args, scene, options);
    section.numbers.start = section.lines.start.c_str();
    section.numbers.pen_down = section.lines.pen_down.c_str();
    section.numbers.pen_up = section.lines.pen_up.c_str();
    section.numbers.end = section.lines.end.c_str();
    job = pack_job(scene, options, &section.numbers);
  } else {
    job = pack_job(scene, options);
  }
  write_file_atomically(args.output, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(job.data()), std::streamsize(job.size()));
  });
}

void print_run(const McuRun& run, int icount_shift) {
  for (std::size_t i = 0; i < run.shapes.size(); ++i) {
    const McuShapeResult& s = run.shapes[i];
    std::printf("shape %zu: %s, %" PRIu32 " marks, %" PRIu32 " points, arena %" PRIu32 " bytes\n",
                i, describe(s.status), s.marks, s.points, s.arena_used);
  }
  std::printf("ram: %" PRIu64 " bytes (static %" PRIu32 " + job %" PRIu32 " + arena %" PRIu32
              "%s + stack %" PRIu32 ")\n",
              run.ram_bytes(), run.static_bytes, run.job_bytes, run.arena_used,
              run.coprocessor ? (" + gcode " + std::to_string(run.gcode_buffer_bytes)).c_str() : "",
              run.stack_bytes);
  if (run.tick_hz > 0) {
    const double ns = double(run.ticks) * 1e9 / double(run.tick_hz);
    std::printf("timer: %" PRIu32 " ticks at %" PRIu32 " Hz\n", run.ticks, run.tick_hz);
    // Under -icount shift=N QEMU's virtual clock advances 2^N ns per instruction.
    if (icount_shift >= 0)
      std::printf("instructions: %.0f (virtual time under -icount shift=%d, +-%.0f)\n",
                  ns / double(1 << icount_shift), icount_shift,
                  1e9 / double(run.tick_hz) / double(1 << icount_shift));
  }
}

void run_unpack(const UnpackArgs& args) {
  const std::vector<std::uint8_t> job = read_binary(args.job);
  const McuRun run = decode_frames(read_binary(args.reply), job_shape_names(job, args.job),
                                   args.reply, job_shapes_follow_width(job, args.job));
  if (run.job_status != JobStatus::ok)
    throw InputError(args.reply, "",
                     std::string("the firmware refused the job: ") + describe(run.job_status));
  if (!run.trap.empty()) throw InputError(args.reply, "", "the firmware trapped: " + run.trap);
  print_run(run, args.icount_shift);
  if (run.coprocessor)
    std::printf("gcode: %s, %" PRIu32 " lines, %" PRIu32 " marks, longest %" PRIu32 " of %" PRIu32
                " points, pass buffers %" PRIu32 " bytes\n",
                describe(run.gcode_status), run.gcode_lines, run.gcode_marks, run.gcode_longest,
                run.gcode_capacity, run.gcode_buffer_bytes);
  if (run.status != wire::FirmwareStatus::ok)
    throw InputError(args.reply, "",
                     std::string("firmware: ") + describe(run.status) +
                         (run.coprocessor && run.gcode_status != wire::GcodeStatus::ok
                              ? std::string(": ") + describe(run.gcode_status)
                              : std::string()));
  if (!args.gcode_out.empty()) {
    if (!run.coprocessor)
      throw InputError(args.reply, "", "G-code frames (pack the job with --gcode)");
    write_file_atomically(args.gcode_out, [&](std::ostream& out) { out << run.gcode; });
  }
  if (!args.output.empty())
    write_file_atomically(args.output,
                          [&](std::ostream& out) { write_marks_json(out, run.marks); });
}
}  // namespace

void add_mcu_commands(CLI::App& app) {
  auto pack = std::make_shared<PackArgs>();
  CLI::App* p = app.add_subcommand("pack", "Write a scene's resolved shapes as a binary job");
  p->add_option("SCENE", pack->scene, "scene file: .json or .svg")->required();
  p->add_option("-o,--output", pack->output, "job file (docs/firmware.md, \"Job format\")")
      ->required();
  p->add_option("--seeding", pack->seeding, "seed placement: grid, line or neighbour")
      ->check(CLI::IsMember({"grid", "line", "neighbour"}))
      ->capture_default_str();
  p->add_option("--step", pack->step, "integration step in mm for every shape")
      ->check(CLI::PositiveNumber);
  p->add_flag("--gcode", pack->gcode,
              "add the G-code section: the firmware plans passes and sends GRBL lines");
  p->add_option("-m,--machine", pack->machine, "GRBL machine profile for --gcode")
      ->capture_default_str();
  p->add_option("--passes", pack->passes, "passes per mark for --gcode: auto, 1, or N")
      ->capture_default_str();
  p->add_option("--gcode-points", pack->gcode_points,
                "pass buffer capacity in points of one mark (default: the longest mark's)")
      ->check(CLI::Range(1u, kJobMaxMarkPoints));
  add_layout_options(p, pack->layout);
  p->add_flag("-q,--quiet", pack->quiet, "no progress or placement summary on stderr");
  p->footer(
      "Examples:\n"
      "  burin pack configs/scenes/default.json -o job.bin\n"
      "  burin pack scene.json -o job.bin --seeding grid --step 0.5\n"
      "  burin pack configs/scenes/default.json --gcode --machine grbl-z-axis --center -o job.bin\n"
      "The job holds every shape after its ops are replayed; scripts/mcu.sh sends it to the "
      "firmware. With --gcode it also carries the nib, feeds, placement (layout options as in "
      "burin gcode) and the profile's pen lines, and the firmware answers with G-code.");
  p->callback([pack] { run_pack(*pack); });

  auto unpack = std::make_shared<UnpackArgs>();
  CLI::App* u = app.add_subcommand(
      "unpack", "Decode the firmware's reply frames into marks JSON and print its figures");
  u->add_option("REPLY", unpack->reply, "bytes the firmware sent on its UART")->required();
  u->add_option("--job", unpack->job, "the job file the reply answers (names the shapes)")
      ->required();
  u->add_option("-o,--output", unpack->output, "marks JSON to write");
  u->add_option("--gcode-out", unpack->gcode_out,
                "G-code file to write from the firmware's 'G' frames (jobs packed with --gcode)");
  u->add_option("--icount-shift", unpack->icount_shift,
                "QEMU ran with -icount shift=N: print the instruction count");
  u->footer(
      "Examples:\n"
      "  burin unpack reply.bin --job job.bin -o marks.json --icount-shift 0\n"
      "  burin unpack reply.bin --job job.bin            # figures only\n"
      "  burin unpack reply.bin --job job.bin --gcode-out out.gcode\n"
      "Prints one line per shape, 'ram: N bytes (...)' and the run time; exits non-zero when "
      "the firmware refused the job, trapped or an engine run failed.");
  u->callback([unpack] { run_unpack(*unpack); });
}

}  // namespace burin::cli
