// Streamline engine speed (issue 2, section 7). Counters: marks, points, us_per_point, arena_MB;
// the time per iteration is the generation alone (arenas are allocated outside the loop).
//   1000 x 1000 mm square, spacing 5 mm, step 0.5 mm: constant diagonal field (also with a
//   fresh, untouched arena per iteration, and with grid seeding), and a vortex
//   the A3 illustration scene configs/scenes/illustration-a3.json (~3,500 marks, 8 shapes)
// Targets (Release, 2 cores): A3 scene < 100 ms; 1000 x 1000 square < 200 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "burin/core/arena_buffer.hpp"
#include "burin/core/engine.hpp"
#include "burin/core/scene_io.hpp"

namespace {

using namespace burin;

struct Tally {
  std::size_t marks = 0, points = 0;
};
void tally(void* context, const MarkView& view) {
  auto* t = static_cast<Tally*>(context);
  ++t->marks;
  t->points += view.count;
}

Tensor tensor_of(double x, double y) {
  const double l = std::hypot(x, y);
  return {x * x / (l * l), x * y / (l * l), y * y / (l * l)};
}

HatchingShape big_square(bool vortex) {
  HatchingShape s;
  s.name = vortex ? "vortex" : "diagonal";
  s.bbox = {0, 0, 1000, 1000};
  s.cols = s.rows = 50;  // Section 3 default for a shape filling a square canvas
  s.width = ScalarGrid(50, 50, 1.0);
  s.spacing = ScalarGrid(50, 50, 5.0);
  s.direction = TensorGrid(50, 50, tensor_of(1, 1));
  if (vortex)
    for (int r = 0; r < 50; ++r)
      for (int c = 0; c < 50; ++c) {
        const Vec2 p = s.cell_centre(c, r);
        s.direction.at(c, r) = tensor_of(-(p.y - 500), p.x - 500);
      }
  s.mask = {{{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}}};
  s.step = 0.5;
  return s;
}

// Arenas are allocated outside the timed loop. `warm`: touched once before it, as a long-lived
// process reserving its memory at configuration would; otherwise each iteration gets a fresh,
// untouched arena, so the kernel's first-touch page faults are part of the time (a one-shot CLI
// run pays them).
void run_shapes(benchmark::State& state, const std::vector<HatchingShape>& shapes, Seeding seeding,
                bool warm = true) {
  std::vector<ArenaBuffer> arenas(shapes.size());
  std::vector<std::size_t> sizes;
  std::vector<EngineOptions> options;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    EngineOptions o;
    o.seeding = seeding;
    o.shape_index = static_cast<int>(i);
    options.push_back(o);
    sizes.push_back(engine_bytes_needed(shapes[i], o));
    arenas[i] = ArenaBuffer(sizes.back());
    if (warm) std::memset(arenas[i].data(), 0, sizes.back());
  }
  Tally t;
  for (auto _ : state) {
    if (!warm) {
      state.PauseTiming();
      for (std::size_t i = 0; i < shapes.size(); ++i) arenas[i] = ArenaBuffer(sizes[i]);
      state.ResumeTiming();
    }
    t = {};
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const EngineRun run =
          run_engine(shapes[i], options[i], arenas[i].data(), sizes[i], MarkSink{&tally, &t});
      if (run.status != EngineStatus::ok) state.SkipWithError(describe(run.status));
    }
    benchmark::DoNotOptimize(t);
  }
  state.counters["marks"] = double(t.marks);
  state.counters["points"] = double(t.points);
  // Google Benchmark prints this inverted rate with an "s" suffix: read it as microseconds.
  state.counters["us_per_point"] =
      benchmark::Counter(double(t.points) * double(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  std::size_t arena_bytes = 0;
  for (std::size_t n : sizes) arena_bytes += n;
  state.counters["arena_MB"] = double(arena_bytes) * 1e-6;
}

void BM_Square1000Diagonal(benchmark::State& state) {
  run_shapes(state, {big_square(false)}, Seeding::neighbour);
}
void BM_Square1000DiagonalColdArena(benchmark::State& state) {
  run_shapes(state, {big_square(false)}, Seeding::neighbour, false);
}
void BM_Square1000Vortex(benchmark::State& state) {
  run_shapes(state, {big_square(true)}, Seeding::neighbour);
}
void BM_Square1000DiagonalGridSeeding(benchmark::State& state) {
  run_shapes(state, {big_square(false)}, Seeding::grid);
}
void BM_IllustrationA3(benchmark::State& state) {
  const Scene scene = load_scene(BURIN_SOURCE_DIR "/configs/scenes/illustration-a3.json");
  run_shapes(state, scene.shapes, Seeding::neighbour);
}

BENCHMARK(BM_Square1000Diagonal)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Square1000DiagonalColdArena)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Square1000Vortex)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Square1000DiagonalGridSeeding)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IllustrationA3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
