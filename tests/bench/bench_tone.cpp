// A picture by its tone (docs/tone.md): a 1000 x 1000 px photograph fitted onto A4 with a
// 0.3 mm nib, hatched and planned. Release build: scripts/bench.sh tone. The picture is
// skimage's camera.png (python3-skimage, CC0) enlarged bilinearly to 1000 x 1000.
// Counters: marks, pen-up mm after ordering (travel_mm) and with plain greedy nearest neighbour
// (greedy_travel_mm), travel_ratio = travel_mm / greedy_travel_mm.
// BM_ToneHatchAndPlan/D/T: hatching + planning of the loaded scene (direction D: 0 kept, 1 from
// the image; tone drive T: 0 spacing, 1 width, 2 both). BM_TonePictureToPlan/T also times the
// load: the picture sampled into the fields and the refinement's engine runs (docs/tone.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

PictureOptions picture_options(bool image_direction, std::int64_t drive) {
  PictureOptions o;
  o.image_direction = image_direction;
  o.settings.drive = drive == 1   ? tone::Drive::width
                     : drive == 2 ? tone::Drive::both
                                  : tone::Drive::spacing;
  return o;
}

// One timed run: hatch and plan `scene`; the greedy baseline is planned outside the timing.
struct Figures {
  double travel = 0, greedy = 0;
  std::size_t marks = 0;
};
void hatch_and_plan(benchmark::State& state, const Scene& scene, const MachineProfile& m,
                    Figures& f) {
  const std::vector<Mark> marks = hatch_scene(scene, HatchOptions{});
  const Plan plan = plan_marks(marks, m, PlanOptions{});
  benchmark::DoNotOptimize(plan.paths.data());
  f.travel = plan.stats.pen_up_mm;
  f.marks = marks.size();
  state.PauseTiming();
  PlanOptions g;
  g.improve = false;
  f.greedy = plan_marks(marks, m, g).stats.pen_up_mm;
  state.ResumeTiming();
}

void report(benchmark::State& state, const Figures& f) {
  state.counters["marks"] = double(f.marks);
  state.counters["travel_mm"] = f.travel;
  state.counters["greedy_travel_mm"] = f.greedy;
  state.counters["travel_ratio"] = f.greedy > 0 ? f.travel / f.greedy : 0;
}

void BM_ToneHatchAndPlan(benchmark::State& state) {
  const std::string picture = big_picture();
  // Sampled (and refined) once, not timed.
  const Scene scene = picture_scene(picture, picture_options(state.range(0) != 0, state.range(1)));
  const MachineProfile m = profile();
  Figures f;
  for (auto _ : state) hatch_and_plan(state, scene, m, f);
  report(state, f);
}
BENCHMARK(BM_ToneHatchAndPlan)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_TonePictureToPlan(benchmark::State& state) {
  const std::string picture = big_picture();  // written once, not timed
  const MachineProfile m = profile();
  Figures f;
  for (auto _ : state) {
    const Scene scene = picture_scene(picture, picture_options(false, state.range(0)));
    hatch_and_plan(state, scene, m, f);
  }
  report(state, f);
}
BENCHMARK(BM_TonePictureToPlan)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace burin

BENCHMARK_MAIN();
