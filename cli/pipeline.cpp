#include "pipeline.hpp"

#include <cstdio>
#include <string>

#include "burin/base/error.hpp"
#include "burin/core/scene_io.hpp"
#include "progress.hpp"

namespace burin::cli {

std::vector<Mark> hatch_with_progress(const Scene& scene, const HatchOptions& hatch, bool quiet,
                                      HatchStats* total) {
  Progress progress("shapes", scene.shapes.size(), quiet);
  return hatch_scene(scene, hatch, total, [&](std::size_t shapes_done, std::size_t marks) {
    progress.update(shapes_done, std::to_string(marks) + " marks");
  });
}

Plan plan_scene_file(const std::string& scene_path, const MachineProfile& machine,
                     const PlanOptions& options, const HatchOptions& hatch, bool quiet) {
  const Scene scene = load_scene(scene_path);
  const std::vector<Mark> marks = hatch_with_progress(scene, hatch, quiet);
  Plan plan;
  {
    Progress progress("marks", marks.size(), quiet);
    progress.update(0, "planning");
    plan = plan_marks(marks, machine, options);
    progress.update(marks.size(), std::to_string(plan.paths.size()) + " pen paths");
  }
  if (!quiet)
    std::fprintf(stderr,
                 "planned %zu marks into %zu pen paths: pen-down %.1f mm, pen-up %.1f mm, "
                 "%zu lifts, about %.0f s\n",
                 marks.size(), plan.paths.size(), plan.stats.pen_down_mm, plan.stats.pen_up_mm,
                 plan.stats.pen_lifts, plan.stats.estimated_seconds);
  return plan;
}

Seeding seeding_of(const std::string& name) {
  if (name == "grid") return Seeding::grid;
  if (name == "line") return Seeding::line;
  return Seeding::neighbour;
}

int parse_passes_option(const std::string& text) {
  if (text == "auto") return 0;
  int value = 0;
  for (char c : text) {
    if (c < '0' || c > '9' || value > 999) value = -1;
    if (value < 0) break;
    value = value * 10 + (c - '0');
  }
  if (text.empty() || value < 1 || value > 999)
    throw InputError("", "--passes",
                     "expected auto or a whole number 1..999, got \"" + text + "\"");
  return value;
}

}  // namespace burin::cli
