// Writing a scene's resolved shapes as a binary job (format: burin/core/job.hpp).
#pragma once
#include <cstdint>
#include <vector>

#include "burin/core/hatch.hpp"
#include "burin/core/job.hpp"
#include "burin/core/scene.hpp"

namespace burin::core {

// The job bytes for every shape of the scene, with `options` applied (the step each shape will
// use is written as its step). Throws std::runtime_error naming the shape if one is invalid or
// too large for the 32-bit sizes of the format.
// With `gcode`, the job carries the G-code co-processor's section (docs/firmware.md).
std::vector<std::uint8_t> pack_job(const Scene& scene, const HatchOptions& options,
                                   const JobGcode* gcode = nullptr);

}  // namespace burin::core
