// Host side of the firmware's wire (burin/core/wire.hpp): the reply frames back into owned
// marks and the run's figures.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "burin/core/engine_status.hpp"
#include "burin/core/job.hpp"
#include "burin/core/mark.hpp"
#include "burin/core/wire.hpp"

namespace burin::core {

struct McuShapeResult {
  EngineStatus status = EngineStatus::ok;
  std::uint32_t marks = 0, points = 0;
  std::uint32_t arena_used = 0;    // bytes carved
  std::uint32_t arena_needed = 0;  // engine_bytes_needed() on the MCU
};

struct McuRun {
  JobStatus job_status = JobStatus::ok;
  std::uint32_t arena_available = 0, job_capacity = 0;  // bytes the firmware has
  std::vector<Mark> marks;
  std::vector<McuShapeResult> shapes;
  bool ended = false;  // an 'E' frame came
  wire::FirmwareStatus status = wire::FirmwareStatus::ok;
  std::uint32_t static_bytes = 0, job_bytes = 0, arena_used = 0, stack_bytes = 0;
  std::uint32_t ticks = 0, tick_hz = 0;  // run time on the board's timer
  std::string trap;                      // what trapped, if a 'T' frame came
  std::string gcode;                     // the 'G' frames' lines, in order
  bool coprocessor = false;              // a 'C' frame came
  wire::GcodeStatus gcode_status = wire::GcodeStatus::ok;
  std::uint32_t gcode_lines = 0, gcode_marks = 0, gcode_capacity = 0, gcode_longest = 0;
  std::uint32_t gcode_buffer_bytes = 0;  // pass buffers, carved beside the engine's arena
  // static data + bss + job + largest arena carved + G-code pass buffers + stack high-water.
  std::uint64_t ram_bytes() const {
    return std::uint64_t(static_bytes) + job_bytes + arena_used + gcode_buffer_bytes + stack_bytes;
  }
};

// Decodes the firmware's reply stream. `shape_names` (from the job) name the marks; a mark of
// shape i gets Mark::passes_follow_width from `shapes_follow_width[i]` (from the job: mark
// frames do not carry it), false past its end. Throws InputError naming `source` and the byte
// offset on a damaged or unknown frame.
McuRun decode_frames(const std::vector<std::uint8_t>& bytes,
                     const std::vector<std::string>& shape_names, const std::string& source,
                     const std::vector<bool>& shapes_follow_width = {});

// The shape names of a job check_job() accepts; throws InputError naming `source` otherwise.
std::vector<std::string> job_shape_names(const std::vector<std::uint8_t>& job,
                                         const std::string& source);
// Per shape of the job, whether its passes follow the width (ShapeView::passes_follow_width);
// throws as job_shape_names().
std::vector<bool> job_shapes_follow_width(const std::vector<std::uint8_t>& job,
                                          const std::string& source);

}  // namespace burin::core
