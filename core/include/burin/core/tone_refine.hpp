// Refinement of tone layers' spacing against the engine's real packing (core/src/tone_refine.cpp,
// docs/tone.md). Host side: runs the engine (hatch_scene) on each layer per round.
#pragma once
#include <vector>

#include "burin/core/scene.hpp"
#include "burin/core/tone.hpp"

namespace burin::core {

// layers[k]'s spacing scaled per cell by (ink its marks lay down) / wanted[k] (the coverage the
// model gives that layer), both blurred over 1.5 x its largest drawing spacing; `rounds` times.
void refine_tone_spacing(std::vector<HatchingShape>& layers,
                         const std::vector<std::vector<double>>& wanted,
                         const tone::Settings& settings, double canvas_w, double canvas_h,
                         int rounds);

}  // namespace burin::core
