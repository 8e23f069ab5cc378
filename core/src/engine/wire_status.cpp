// Descriptions of the firmware's end-of-job status (stable numbers, burin/core/wire.hpp).
#include "burin/core/wire.hpp"

namespace burin::core::wire {

const char* describe(FirmwareStatus status) {
  switch (status) {
    case FirmwareStatus::ok:
      return "ok";
    case FirmwareStatus::job_refused:
      return "job refused";
    case FirmwareStatus::engine_failed:
      return "engine stopped with an error";
    case FirmwareStatus::trapped:
      return "firmware trapped (heap use or fault)";
    case FirmwareStatus::gcode_failed:
      return "G-code co-processor stopped";
  }
  return "unknown firmware status";
}

const char* describe(GcodeStatus status) {
  switch (status) {
    case GcodeStatus::ok:
      return "ok";
    case GcodeStatus::mark_too_long:
      return "a mark has more points than the job's G-code pass buffers hold (mark_points)";
    case GcodeStatus::line_too_long:
      return "a G-code line would exceed GRBL's 80-character line buffer";
    case GcodeStatus::no_room:
      return "the G-code pass buffers do not fit beside the engine's arena";
  }
  return "unknown G-code status";
}

}  // namespace burin::core::wire
