#include "pipeline.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>

#include "burin/core/error.hpp"
#include "burin/core/scene_io.hpp"
#include "progress.hpp"

namespace burin::cli {

std::vector<Mark> hatch_with_progress(const Scene& scene, const HatchOptions& hatch, bool quiet,
                                      HatchStats* total) {
  std::vector<Mark> marks;
  Progress progress("shapes", scene.shapes.size(), quiet);
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    Scene one;
    one.canvas_width = scene.canvas_width;
    one.canvas_height = scene.canvas_height;
    one.source = scene.source;
    one.shapes.push_back(scene.shapes[i]);
    HatchStats stats;
    std::vector<Mark> part = hatch_scene(one, hatch, &stats);
    for (Mark& m : part) m.shape_index = int(i);
    marks.insert(marks.end(), std::make_move_iterator(part.begin()),
                 std::make_move_iterator(part.end()));
    if (total) {
      total->marks += stats.marks;
      total->points += stats.points;
      total->arena_bytes = std::max(total->arena_bytes, stats.arena_bytes);
      total->milliseconds += stats.milliseconds;
    }
    progress.update(i + 1, std::to_string(marks.size()) + " marks");
  }
  return marks;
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
