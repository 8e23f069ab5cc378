// Internal to the ops recipe: the replay handler of each op (ops_replay.cpp), named by the op
// registry (op_schema.cpp), and what a handler is given besides the op and the shapes.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "burin/core/op_schema.hpp"
#include "burin/core/scene.hpp"

namespace burin::core::ops {

struct OpContext {
  const Scene& scene;
  const std::string& file;
  const std::string& scene_dir;
  std::size_t index;
};

using Shapes = std::vector<HatchingShape>;

void create_from_strokes_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void create_from_curve_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void mask_op(const OpReader& op, const OpContext& cx, Shapes& shapes);  // add and remove
void fill_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void width_from_image_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void multiply_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void density_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void crosshatch_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void blend_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void multi_dir_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void tone_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void feather_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void opacity_image_op(const OpReader& op, const OpContext& cx, Shapes& shapes);
void barrier_op(const OpReader& op, const OpContext& cx, Shapes& shapes);

}  // namespace burin::core::ops
