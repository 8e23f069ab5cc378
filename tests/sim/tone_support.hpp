// Shared by the tone tests and the tone benchmark: a scene with one tone-target shape run
// through hatching, planning and the raster, and the tone metric of the result.
#pragma once
#include <algorithm>
#include <string>
#include <vector>

#include "burin/core/hatch.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/machine/profile.hpp"
#include "burin/sim/raster.hpp"
#include "burin/sim/tone_metric.hpp"

namespace burin::tone_test {

using namespace burin::gcode;  // fixtures of the planner's tests

inline MachineProfile servo_profile() {
  return load_machine_profile(std::string(BURIN_SOURCE_DIR) +
                              "/configs/machines/generic-grbl-servo.toml");
}

// Largest spacing among the cells that draw (width > 0), over every shape.
inline double largest_drawn_spacing(const core::Scene& scene) {
  double s = 0;
  for (const core::HatchingShape& shape : scene.shapes)
    for (std::size_t i = 0; i < shape.spacing.size(); ++i)
      if (shape.width.values[i] > 0) s = std::max(s, shape.spacing.values[i]);
  return s;
}

struct TonePlot {
  core::Scene scene;
  Plan plan;
  sim::TonePicture picture;  // the plot's raster, 10 px/mm
  double sigma = 1;          // mm, the metric's blur
};

inline TonePlot plot_scene(const core::Scene& scene) {
  TonePlot out;
  out.scene = scene;
  const std::vector<core::Mark> marks = hatch_scene(out.scene, core::HatchOptions{});
  PlanOptions po;
  po.improve = false;  // ordering does not change the ink
  const MachineProfile profile = servo_profile();
  out.plan = plan_marks(marks, profile, po);
  const sim::Raster raster = sim::render_plan(out.plan, profile, "", sim::RasterOptions{10, false});
  out.picture = {raster.width_px(), raster.height_px(), 10, raster.darkness()};
  out.sigma = sim::tone_sigma(largest_drawn_spacing(out.scene));
  return out;
}

inline TonePlot plot_tone(const std::string& scene_json) {
  return plot_scene(core::parse_scene_json(scene_json, "tone-test.json"));
}

}  // namespace burin::tone_test
