// A picture by its tone (docs/tone.md): a 1000 x 1000 px photograph fitted onto A4 with a
// 0.3 mm nib, hatched and planned. Release build: scripts/bench.sh tone. The picture is
// skimage's camera.png (python3-skimage, CC0) enlarged bilinearly to 1000 x 1000.
// Counters: marks, pen-up mm after ordering (travel_mm) and with plain greedy nearest neighbour
// (greedy_travel_mm), travel_ratio = travel_mm / greedy_travel_mm.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "burin/core/hatch.hpp"
#include "burin/core/tone_target.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/machine/profile.hpp"

namespace burin {

using namespace burin::core;   // scenes, marks, fields and the engine
using namespace burin::gcode;  // the planner and the writers
namespace {

std::string big_picture() {
  const std::string out =
      (std::filesystem::temp_directory_path() / "burin-bench-tone-1000.png").string();
  const GreyImage src = load_grey_image("/usr/lib/python3/dist-packages/skimage/data/camera.png");
  GreyImage big{1000, 1000, {}};
  for (int y = 0; y < 1000; ++y)
    for (int x = 0; x < 1000; ++x) {
      const double sx = std::clamp((x + 0.5) * src.width / 1000.0 - 0.5, 0.0, src.width - 1.0);
      const double sy = std::clamp((y + 0.5) * src.height / 1000.0 - 0.5, 0.0, src.height - 1.0);
      const int x0 = int(sx), y0 = int(sy);
      const int x1 = std::min(x0 + 1, src.width - 1), y1 = std::min(y0 + 1, src.height - 1);
      const double fx = sx - x0, fy = sy - y0;
      auto at = [&](int xx, int yy) { return src.darkness[std::size_t(yy) * src.width + xx]; };
      big.darkness.push_back((1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) +
                             fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1)));
    }
  save_grey_png(out, big);
  return out;
}

MachineProfile profile() {
  return load_machine_profile(std::string(BURIN_SOURCE_DIR) +
                              "/configs/machines/generic-grbl-servo.toml");
}

void BM_ToneHatchAndPlan(benchmark::State& state) {
  const bool image_direction = state.range(0) != 0;
  PictureOptions o;
  o.image_direction = image_direction;
  const Scene scene = picture_scene(big_picture(), o);  // sampled once, not timed
  const MachineProfile m = profile();
  double travel = 0, greedy = 0;
  std::size_t marks_n = 0;
  for (auto _ : state) {
    const std::vector<Mark> marks = hatch_scene(scene, HatchOptions{});
    const Plan plan = plan_marks(marks, m, PlanOptions{});
    benchmark::DoNotOptimize(plan.paths.data());
    travel = plan.stats.pen_up_mm;
    marks_n = marks.size();
    state.PauseTiming();
    PlanOptions g;
    g.improve = false;
    greedy = plan_marks(marks, m, g).stats.pen_up_mm;
    state.ResumeTiming();
  }
  state.counters["marks"] = double(marks_n);
  state.counters["travel_mm"] = travel;
  state.counters["greedy_travel_mm"] = greedy;
  state.counters["travel_ratio"] = greedy > 0 ? travel / greedy : 0;
}
BENCHMARK(BM_ToneHatchAndPlan)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace burin

BENCHMARK_MAIN();
