// A hatching shape's recipe: the operations of paper Sections 4-5, stored as the shape's "ops"
// array in the scene file and replayed on load (docs/operations.md).
#pragma once
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "burin/core/scene.hpp"

namespace burin::core {

// Applies ops (a JSON array) in order to `base`, which the scene loader built from the shape's
// own keys. Returns the resulting shapes: one, or 1 + n for a crosshatch op. `file` and
// `json_path` (e.g. "/shapes/2/ops") locate errors, thrown as InputError naming the op index.
// `scene_dir` resolves relative paths (width-from-image PNGs).
std::vector<HatchingShape> replay_ops(HatchingShape base, const nlohmann::json& ops,
                                      const Scene& scene, const std::string& file,
                                      const std::string& json_path, const std::string& scene_dir);

// True when the first op creates the shape (create_from_strokes / create_from_curve), in which
// case the shape needs no "mask" of its own.
bool ops_create_shape(const nlohmann::json& ops);

}  // namespace burin::core
