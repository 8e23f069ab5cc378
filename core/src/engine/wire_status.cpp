// Descriptions of the firmware's end-of-job status (stable numbers, burin/core/wire.hpp).
#include "burin/core/wire.hpp"

namespace burin::wire {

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
  }
  return "unknown firmware status";
}

}  // namespace burin::wire
