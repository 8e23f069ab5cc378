// burin pack SCENE -o job.bin and burin unpack REPLY --job job.bin -o marks.json: the host ends
// of the firmware's wire (docs/firmware.md). scripts/mcu.sh runs them around QEMU.
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>

#include "burin/base/atomic_file.hpp"
#include "burin/base/error.hpp"
#include "burin/core/job_writer.hpp"
#include "burin/core/marks_io.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/core/wire_decode.hpp"
#include "commands.hpp"
#include "pipeline.hpp"

namespace burin::cli {

namespace {
constexpr std::size_t kMaxBinaryBytes = std::size_t(256) << 20;  // a job or reply, bytes

struct PackArgs {
  std::string scene, output, seeding = "neighbour";
  double step = 0;  // mm; 0 = each shape's own
};

struct UnpackArgs {
  std::string reply, job, output;
  int icount_shift = -1;  // QEMU -icount shift the reply was produced with; -1 = not known
};

std::vector<std::uint8_t> read_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "a readable file");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  if (bytes.size() > kMaxBinaryBytes) throw InputError(path, "", "at most 256 MiB");
  return bytes;
}

void run_pack(const PackArgs& args) {
  const Scene scene = load_scene(args.scene);
  HatchOptions options;
  options.seeding = seeding_of(args.seeding);
  options.step = args.step;
  const std::vector<std::uint8_t> job = pack_job(scene, options);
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
              " + stack %" PRIu32 ")\n",
              run.ram_bytes(), run.static_bytes, run.job_bytes, run.arena_used, run.stack_bytes);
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
  const std::vector<std::string> names = job_shape_names(read_binary(args.job), args.job);
  const McuRun run = decode_frames(read_binary(args.reply), names, args.reply);
  if (run.job_status != JobStatus::ok)
    throw InputError(args.reply, "",
                     std::string("the firmware refused the job: ") + describe(run.job_status));
  if (!run.trap.empty()) throw InputError(args.reply, "", "the firmware trapped: " + run.trap);
  print_run(run, args.icount_shift);
  if (run.status != wire::FirmwareStatus::ok)
    throw InputError(args.reply, "", std::string("firmware: ") + describe(run.status));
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
  p->footer(
      "Examples:\n"
      "  burin pack configs/scenes/default.json -o job.bin\n"
      "  burin pack scene.json -o job.bin --seeding grid --step 0.5\n"
      "The job holds every shape after its ops are replayed; scripts/mcu.sh sends it to the "
      "firmware.");
  p->callback([pack] { run_pack(*pack); });

  auto unpack = std::make_shared<UnpackArgs>();
  CLI::App* u = app.add_subcommand(
      "unpack", "Decode the firmware's reply frames into marks JSON and print its figures");
  u->add_option("REPLY", unpack->reply, "bytes the firmware sent on its UART")->required();
  u->add_option("--job", unpack->job, "the job file the reply answers (names the shapes)")
      ->required();
  u->add_option("-o,--output", unpack->output, "marks JSON to write");
  u->add_option("--icount-shift", unpack->icount_shift,
                "QEMU ran with -icount shift=N: print the instruction count");
  u->footer(
      "Examples:\n"
      "  burin unpack reply.bin --job job.bin -o marks.json --icount-shift 0\n"
      "  burin unpack reply.bin --job job.bin            # figures only\n"
      "Prints one line per shape, 'ram: N bytes (...)' and the run time; exits non-zero when "
      "the firmware refused the job, trapped or an engine run failed.");
  u->callback([unpack] { run_unpack(*unpack); });
}

}  // namespace burin::cli
