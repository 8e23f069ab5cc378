// The hatching firmware: one job in on the UART, its marks out as frames, then exit (QEMU) —
// see docs/firmware.md for the protocol. All memory is static: the job buffer, the engine's
// arena and the stack; the heap traps.
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "board.h"
#include "burin/core/engine.hpp"
#include "burin/core/job.hpp"
#include "burin/core/wire.hpp"
#include "frames.hpp"
#include "gcode_out.hpp"

using namespace burin::core;  // the engine, the job and the wire frames

#ifndef BURIN_FW_JOB_BYTES
#define BURIN_FW_JOB_BYTES (256 * 1024)
#endif
#ifndef BURIN_FW_ARENA_BYTES
#define BURIN_FW_ARENA_BYTES (1024 * 1024)
#endif

namespace {
using namespace burin;
using wire::FirmwareStatus;
using wire::FrameType;

constexpr std::uint32_t kByteTimeoutTicks = 2 * BOARD_TIMER_HZ;  // 2 s between bytes at most

alignas(64) __attribute__((section(".job_buffer"))) std::uint8_t job[BURIN_FW_JOB_BYTES];
alignas(64) __attribute__((section(".arena_buffer"))) std::uint8_t arena[BURIN_FW_ARENA_BYTES];

// The G-code co-processor, when the job has its section.
fw::GcodeOut gcode_out;
JobGcode gcode_settings;
bool gcode_mode = false;

constexpr std::size_t align64(std::size_t n) {
  return (n + 63) / 64 * 64;
}
// The pass buffers sit at the arena's top, the engine gets what is below them.
std::size_t gcode_bytes() {
  return gcode_mode ? align64(fw::GcodeOut::bytes_needed(gcode_settings)) : 0;
}

struct Totals {
  std::uint32_t job_bytes = 0;
  std::uint32_t arena_used = 0;  // largest arena carved by one shape
};

// Reads n bytes into dst; false on a silent line.
bool receive(std::uint8_t* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const int c = board_uart_get(kByteTimeoutTicks);
    if (c < 0) return false;
    dst[i] = static_cast<std::uint8_t>(c);
  }
  return true;
}

void send_job_reply(JobStatus st, const JobHeader& h) {
  const std::uint32_t head[wire::job_field::count] = {static_cast<std::uint8_t>(st), h.shape_count,
                                                      h.arena_bytes, sizeof arena, sizeof job};
  const fw::Frame f(FrameType::job, head);
}

void send_end(FirmwareStatus st, const Totals& t, std::uint32_t ticks) {
  const std::uint32_t head[wire::end_field::count] = {static_cast<std::uint8_t>(st),
                                                      board_static_bytes(),
                                                      t.job_bytes,
                                                      t.arena_used,
                                                      board_stack_high_water(),
                                                      ticks,
                                                      BOARD_TIMER_HZ};
  const fw::Frame f(FrameType::end, head);
}

// `context` is the ShapeView being hatched; the mark names its index (EngineOptions).
void emit_mark(void* context, const MarkView& m) {
  const auto& shape = *static_cast<const ShapeView*>(context);
  if (gcode_mode) {
    gcode_out.mark(m, shape.passes_follow_width);
    return;
  }
  const auto count = static_cast<std::uint32_t>(m.count);
  const std::uint32_t head[wire::mark_field::count] = {static_cast<std::uint16_t>(m.shape_index),
                                                       static_cast<std::uint16_t>(m.pen), count};
  fw::Frame f(FrameType::mark, head, count * wire::kPointBytes);
  for (std::size_t i = 0; i < m.count; ++i) {
    f.f32(static_cast<float>(m.points[i].x));
    f.f32(static_cast<float>(m.points[i].y));
    f.f32(static_cast<float>(core::ink_width(m.points[i].width)));
  }
}

// Not inlined: its head array would otherwise sit in hatch_job's frame, under the engine's
// deepest calls, and raise the stack high-water.
[[gnu::noinline]] void send_shape_done(int index, const EngineRun& run, std::size_t needed) {
  const std::uint32_t head[wire::shape_done_field::count] = {
      static_cast<std::uint16_t>(index),          static_cast<std::uint8_t>(run.status),
      static_cast<std::uint32_t>(run.marks),      static_cast<std::uint32_t>(run.points),
      static_cast<std::uint32_t>(run.arena_used), static_cast<std::uint32_t>(needed)};
  const fw::Frame f(FrameType::shape_done, head);
}

// Receives and checks the job; its status (ok or why not) has been replied when this returns.
JobStatus receive_job(JobHeader& h) {
  JobStatus st = receive(job, kJobHeaderBytes) ? read_job_header(job, kJobHeaderBytes, h)
                                               : JobStatus::truncated;
  if (st == JobStatus::ok && (h.total_bytes > sizeof job || h.arena_bytes > sizeof arena))
    st = JobStatus::too_big;
  if (st == JobStatus::ok && !receive(job + kJobHeaderBytes, h.total_bytes - kJobHeaderBytes))
    st = JobStatus::truncated;
  if (st == JobStatus::ok) st = check_job(job, h.total_bytes, h);
  if (st == JobStatus::ok && (h.sections & kJobSectionGcode)) {
    gcode_mode = read_job_gcode(job, h, gcode_settings);
    if (!gcode_mode) st = JobStatus::bad_record;
  }
  if (st == JobStatus::ok && gcode_bytes() > sizeof arena - h.arena_bytes) st = JobStatus::too_big;
  send_job_reply(st, h);
  return st;
}

FirmwareStatus hatch_job(const JobHeader& h, Totals& totals) {
  JobShapes shapes(job, h);
  ShapeView shape;
  int index = 0;
  FirmwareStatus result = FirmwareStatus::ok;
  while (shapes.next(shape)) {
    EngineOptions eo;
    eo.seeding = h.seeding;
    eo.shape_index = index;
    // The capacities the writer measured for this shape: the arena it really uses.
    eo.sizes = read_job_sizes(job, h, static_cast<std::uint32_t>(index));
    const std::size_t needed = engine_bytes_needed(shape, eo);
    // A shape larger than the arena comes back as arena_exhausted: run_engine checks.
    const EngineRun run =
        run_engine(shape, eo, arena, sizeof arena - gcode_bytes(), {&emit_mark, &shape});
    if (run.status != EngineStatus::ok) result = FirmwareStatus::engine_failed;
    if (run.arena_used > totals.arena_used)
      totals.arena_used = static_cast<std::uint32_t>(run.arena_used);
    send_shape_done(index, run, needed);
    ++index;
  }
  return result;
}
}  // namespace

extern "C" void board_trap(std::uint32_t code, const char* what) {
  const std::size_t n = std::strlen(what) + 1;
  {
    const std::uint32_t head[wire::trap_field::count] = {code};
    fw::Frame f(FrameType::trap, head, static_cast<std::uint32_t>(n));
    f.bytes(reinterpret_cast<const std::uint8_t*>(what), n);
  }
  send_end(FirmwareStatus::trapped, Totals{}, board_timer_ticks());
  board_exit(3);
}

int main() {
  board_uart_init();
  board_timer_start();
#ifdef BURIN_FW_HEAP_SELFTEST
  // The heap trap's own test (tests/firmware): a call the linker cannot drop.
  void* volatile sink = std::malloc(16);
  (void)sink;
#endif
  JobHeader h;
  Totals totals;
  if (receive_job(h) != JobStatus::ok) {
    send_end(FirmwareStatus::job_refused, totals, board_timer_ticks());
    return 1;
  }
  totals.job_bytes = h.total_bytes;
  const std::uint32_t t0 = board_timer_ticks();
  if (gcode_mode)
    gcode_out.begin(gcode_settings, arena + sizeof arena - gcode_bytes(), gcode_bytes());
  FirmwareStatus st = hatch_job(h, totals);
  if (gcode_mode && gcode_out.finish() != wire::GcodeStatus::ok && st == FirmwareStatus::ok)
    st = FirmwareStatus::gcode_failed;
  send_end(st, totals, board_timer_ticks() - t0);
  return st == FirmwareStatus::ok ? 0 : 2;
}
