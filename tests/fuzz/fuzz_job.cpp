// libFuzzer: the binary job reader (shared with the firmware) on any byte string either refuses
// it with a JobStatus or yields shapes whose every array lies inside the buffer; an accepted
// job's shapes also go through engine_bytes_needed(), which reads all of them. ASan checks the
// "inside the buffer" part. The CRC would make nearly every mutation a bad_crc, so inputs
// starting with "BJOB" get their CRC fixed first and the fuzzer reaches the record checks and
// the G-code section's.
//
// Inputs starting with the frame sync byte 0xA5 are a firmware reply stream instead: every
// frame's CRC is fixed the same way, so the fuzzer reaches every frame type of the table
// (burin/core/wire_frames.hpp) and its size checks; decode_frames() either throws InputError or
// returns, and each frame head the table decodes encodes back to the same field values.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "burin/base/error.hpp"
#include "burin/core/engine.hpp"
#include "burin/core/job.hpp"
#include "burin/core/wire_decode.hpp"
#include "burin/core/wire_frames.hpp"

namespace wire = burin::core::wire;

namespace {

// The table's head coding both ways: decode, encode, decode gives the same values.
void check_head(const std::uint8_t* payload, std::size_t n, std::uint8_t type) {
  const wire::FrameLayout* f = wire::find_layout(static_cast<wire::FrameType>(type));
  if (f == nullptr || n < f->head_bytes) return;
  std::uint32_t v[wire::kMaxFields], again[wire::kMaxFields];
  std::uint8_t head[wire::kMaxHeadBytes];
  wire::decode_head(*f, payload, v);
  wire::encode_head(*f, v, head);
  wire::decode_head(*f, head, again);
  if (std::memcmp(v, again, f->field_count * sizeof v[0]) != 0) __builtin_trap();
}

int fuzz_frames(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  for (std::size_t i = 0; i + wire::kFrameOverhead <= bytes.size();) {
    std::uint32_t n;
    std::memcpy(&n, &bytes[i + 2], 4);
    if (n > bytes.size() - i - wire::kFrameOverhead) break;
    const std::uint32_t crc = burin::core::crc32_update(0, &bytes[i + 1], 5 + std::size_t(n));
    wire::put_u32(&bytes[i + 6 + n], crc);
    check_head(&bytes[i + 6], n, bytes[i + 1]);
    i += wire::kFrameOverhead + n;
  }
  try {
    const burin::core::McuRun run = burin::core::decode_frames(bytes, {"a", "b"}, "fuzz");
    for (const burin::core::Mark& m : run.marks)
      if (m.shape_index < 0 || m.shape_index > 1) __builtin_trap();
  } catch (const burin::InputError&) {
  }
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 0 && data[0] == wire::kSync) return fuzz_frames(data, size);
  std::vector<double> storage(size / 8 + 1);  // 8-aligned, as the firmware's job buffer
  auto* b = reinterpret_cast<std::uint8_t*>(storage.data());
  std::memcpy(b, data, size);
  if (size >= burin::core::kJobHeaderBytes) {
    std::uint32_t total;
    std::memcpy(&total, b + 8, 4);
    if (total >= burin::core::kJobHeaderBytes && total <= size) {
      std::uint32_t crc = burin::core::crc32_update(0, b, 28);
      crc = burin::core::crc32_update(crc, b + burin::core::kJobHeaderBytes,
                                      total - burin::core::kJobHeaderBytes);
      std::memcpy(b + 28, &crc, 4);
    }
  }
  burin::core::JobHeader h;
  if (burin::core::check_job(b, size, h) != burin::core::JobStatus::ok) return 0;
  burin::core::JobShapes shapes(b, h);
  burin::core::ShapeView v;
  std::uint32_t n = 0;
  while (shapes.next(v)) {
    ++n;
    burin::core::EngineOptions eo;
    eo.seeding = h.seeding;
    (void)burin::core::engine_bytes_needed(v, eo);
    // The sizes section's caps, whatever their values, only lower the shape's bounds.
    eo.sizes = burin::core::read_job_sizes(b, h, n - 1);
    (void)burin::core::engine_bytes_needed(v, eo);
    // Every grid value, whatever its coding, is read: the sanitizers see any overrun.
    double sum = 0;
    for (std::size_t i = 0; i < v.width.size(); ++i)
      sum += v.width[i] + v.spacing[i] + v.direction[i].xx + v.direction[i].xy + v.direction[i].yy;
    if (sum != sum && v.width.dec != nullptr) __builtin_trap();  // decimals are always finite
    for (const auto curve : v.mask)
      for (burin::Vec2 p : curve) (void)p;
    for (const auto curve : v.barriers)
      for (burin::Vec2 p : curve) (void)p;
  }
  if (n != h.shape_count) __builtin_trap();  // check_job accepted what JobShapes cannot walk
  // The G-code section: accepted by check_job means readable, texts NUL-terminated inside.
  burin::core::JobGcode g;
  if ((h.sections & burin::core::kJobSectionGcode) && !burin::core::read_job_gcode(b, h, g))
    __builtin_trap();
  if (h.sections & burin::core::kJobSectionGcode)
    for (const char* t : {g.start, g.pen_down, g.pen_up, g.end})
      if (std::strlen(t) >= burin::core::kJobMaxGcodeText) __builtin_trap();
  return 0;
}
