// Speed of the barrier-respecting direction solve (paper 5.2; docs/operations.md):
// multi-dir on the paper's 200 x 243 torso grid (target <= 0.3 s) and on 500 x 500 with a
// barrier (target <= 1 s). "First" clears the factorization cache before every solve (analysis
// + factorization + solve); "Repeated" re-runs on an unchanged constraint pattern and reuses
// the cached factorization (solve only). Run: build-rel/tests/bench/bench_ops
#include <benchmark/benchmark.h>

#include <cmath>

#include "burin/core/fields.hpp"
#include "burin/core/laplacian.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

HatchingShape make_shape(int cols, int rows, double cell) {
  HatchingShape s;
  s.name = "bench";
  s.bbox = {0, 0, cols * cell, rows * cell};
  s.cols = cols;
  s.rows = rows;
  s.width = ScalarGrid(cols, rows, 0.5);
  s.spacing = ScalarGrid(cols, rows, 1.0);
  s.direction = TensorGrid(cols, rows, Tensor{});
  return s;
}

// Wavy guide strokes across the shape, like the cross-section guides of Fig. 19.
std::vector<Polyline> guides(const HatchingShape& s, int count) {
  std::vector<Polyline> out;
  for (int g = 0; g < count; ++g) {
    Polyline p;
    const double y = s.bbox.height() * (g + 0.5) / count;
    for (int k = 0; k <= 40; ++k) {
      const double x = s.bbox.width() * (0.05 + 0.9 * k / 40.0);
      p.push_back({x, y + 0.04 * s.bbox.height() * std::sin(6.0 * k / 40.0 + g)});
    }
    out.push_back(std::move(p));
  }
  return out;
}

// The torso: 200 x 243 cells (paper Fig. 1), two curved barriers (the arm and a fold).
HatchingShape torso() {
  HatchingShape s = make_shape(200, 243, 0.5);
  Polyline arm, fold;
  for (int k = 0; k <= 30; ++k) {
    const double t = k / 30.0;
    arm.push_back({20 + 30 * t, 10 + 90 * t + 8 * std::sin(3 * t)});
    fold.push_back({55 + 30 * t, 70 + 40 * std::sin(2 * t)});
  }
  s.barriers = {arm, fold};
  return s;
}

HatchingShape square_with_barrier() {
  HatchingShape s = make_shape(500, 500, 0.4);
  s.barriers = {{{40, 20}, {120, 160}, {160, 150}}};
  return s;
}

void run_multi_dir(benchmark::State& state, const HatchingShape& base, bool first) {
  const auto g = guides(base, 5);
  if (!first) {
    HatchingShape warm = base;
    apply_multi_dir(warm, g);  // factorize once
  }
  for (auto _ : state) {
    state.PauseTiming();
    if (first) clear_laplacian_cache();
    HatchingShape s = base;
    state.ResumeTiming();
    const LaplaceResult r = apply_multi_dir(s, g);
    benchmark::DoNotOptimize(s.direction.values.data());
    if (r.reused_factorization == first) state.SkipWithError("cache did not behave as intended");
    state.counters["unknowns"] = double(r.unknowns);
  }
}

void BM_MultiDir_Torso200x243_First(benchmark::State& st) {
  run_multi_dir(st, torso(), true);
}
void BM_MultiDir_Torso200x243_Repeated(benchmark::State& st) {
  run_multi_dir(st, torso(), false);
}
void BM_MultiDir_500x500Barrier_First(benchmark::State& st) {
  run_multi_dir(st, square_with_barrier(), true);
}
void BM_MultiDir_500x500Barrier_Repeated(benchmark::State& st) {
  run_multi_dir(st, square_with_barrier(), false);
}

BENCHMARK(BM_MultiDir_Torso200x243_First)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_MultiDir_Torso200x243_Repeated)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_MultiDir_500x500Barrier_First)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_MultiDir_500x500Barrier_Repeated)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
}  // namespace burin

BENCHMARK_MAIN();
