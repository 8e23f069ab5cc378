#include "burin/core/engine_status.hpp"

#include "burin/base/text_table.hpp"

namespace burin::core {

namespace {
constexpr TextRow<EngineStatus> kTable[] = {
    {EngineStatus::ok, "ok"},
    {EngineStatus::arena_exhausted, "engine arena exhausted (smaller than bytes_needed)"},
    {EngineStatus::too_many_points,
     "point capacity reached (scene too dense for the memory limit)"},
    {EngineStatus::too_many_seeds, "seed queue capacity reached"},
    {EngineStatus::too_many_marks, "mark capacity reached"},
    {EngineStatus::invalid_shape, "invalid shape (empty grid, non-positive spacing or empty bbox)"},
    {EngineStatus::sink_stopped, "stopped by the mark sink"},
    {EngineStatus::mask_too_complex, "a single integration step crosses more than 64 mask edges"},
    {EngineStatus::streamline_too_long,
     "a streamline outgrew its buffer (8 x the bbox half-perimeter); use a larger step"},
};
}  // namespace

const char* describe(EngineStatus status) {
  return text_of(kTable, status, "unknown status");
}

}  // namespace burin::core
