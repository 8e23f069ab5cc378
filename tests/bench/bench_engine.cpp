// Streamline engine speed (docs/engine.md, "Speed"). Counters: marks, points, us_per_point,
// arena_MB; the time per iteration is the generation alone (arenas are allocated outside the loop).
//   1000 x 1000 mm square, spacing 5 mm, step 0.5 mm: constant diagonal field (also with a
//   fresh, untouched arena per iteration, and with grid seeding), and a vortex
//   the A3 illustration scene configs/scenes/illustration-a3.json (~3,500 marks, 8 shapes)
// Targets (Release, 2 cores): A3 scene < 100 ms; 1000 x 1000 square < 200 ms.
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "burin/core/arena_buffer.hpp"
#include "burin/core/engine.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/core/shape_view_host.hpp"
#include "core/shape_builder.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace {

using namespace burin;

HatchingShape big_square(bool vortex) {
  // 50 x 50: the Section 3 default for a shape filling a square canvas.
  HatchingShape s = test::square_shape(1000, 50, 5.0, 1.0, -45);  // diagonal (1, 1), y down
  s.name = vortex ? "vortex" : "diagonal";
  if (vortex)
    test::set_directions(s, [](Vec2 p) { return test::tensor_vec({-(p.y - 500), p.x - 500}); });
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
  test::MarkTally t;
  for (auto _ : state) {
    if (!warm) {
      state.PauseTiming();
      for (std::size_t i = 0; i < shapes.size(); ++i) arenas[i] = ArenaBuffer(sizes[i]);
      state.ResumeTiming();
    }
    t = {};
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const EngineRun run = run_engine(shapes[i], options[i], arenas[i].data(), sizes[i],
                                       MarkSink{&test::tally_mark, &t});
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
