// EBB motion planning speed (Release build: scripts/bench.sh ebb): the A3 illustration's pen
// paths (hatched and ordered once, outside the timing) planned into LM moves. Target: <= 0.3 s.
#include <benchmark/benchmark.h>

#include "burin/core/hatch.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/gcode/dialect_writer.hpp"
#include "burin/gcode/ebb_plan.hpp"
#include "burin/gcode/plan.hpp"

namespace burin {

using namespace burin::core;   // scenes, marks, fields and the engine
using namespace burin::gcode;  // the planner and the writers
namespace {

// The A3 illustration's marks (hatched once, outside the timing) planned as pen paths for
// `machine`, on `placement`.
Plan a3_pen_paths(const MachineProfile& machine, const Placement& placement) {
  const Scene scene = load_scene(BURIN_SOURCE_DIR "/configs/scenes/illustration-a3.json");
  return plan_marks(hatch_scene(scene, HatchOptions{}), machine, PlanOptions{}, placement);
}

void BM_EbbPlanA3Illustration(benchmark::State& state) {
  const MachineProfile machine =
      load_machine_profile(BURIN_SOURCE_DIR "/configs/machines/grbl-z-axis.toml");
  const Plan plan = a3_pen_paths(machine, unplaced(machine, machine.paper("A3")));
  const std::vector<gcode::ebb::PlanPath> paths = gcode::ebb::ebb_paths(plan);
  const long long home[2] = {0, 0};
  gcode::ebb::EbbPlan ebb;
  for (auto _ : state)
    ebb = gcode::ebb::plan_ebb_motion(paths, gcode::ebb::EbbLimits{}, gcode::ebb::MoveSyntax::lm,
                                      home);
  state.counters["pen_paths"] = double(paths.size());
  state.counters["lm_moves"] = double(ebb.moves.size());
  state.counters["planned_minutes"] = ebb.seconds / 60;
}
BENCHMARK(BM_EbbPlanA3Illustration)->Unit(benchmark::kMillisecond);

// The same through the registered dialect, as `burin ebb` runs it: the A3 illustration planned
// for the axidraw-v3-a3 profile into its job lines (motion planning, LM text, each line's
// meaning).
void BM_EbbWriteA3Illustration(benchmark::State& state) {
  const MachineProfile machine =
      load_machine_profile(BURIN_SOURCE_DIR "/configs/machines/axidraw-v3-a3.toml");
  // Turned onto the machine's A3-landscape sheet, as `burin ebb` places it (orientation auto).
  const Plan plan =
      a3_pen_paths(machine, place_drawing(machine, LayoutOptions{}, {297, 420}, {0, 0, 297, 420}));
  std::vector<OutputLine> lines;
  for (auto _ : state) lines = write_job(plan, machine);
  state.counters["pen_paths"] = double(plan.paths.size());
  state.counters["lines"] = double(lines.size());
}
BENCHMARK(BM_EbbWriteA3Illustration)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace burin

BENCHMARK_MAIN();
