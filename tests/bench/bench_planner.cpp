// Pen-path planning speed and quality (Release build: scripts/bench.sh planner).
// Counters: travel_ratio = pen-up travel after 2-opt/Or-opt / plain greedy nearest neighbour
// (same input, same run); improve_s = seconds of the improvement pass alone.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdint>

#include "burin/core/hatch.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/gcode/order.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/gcode/writers.hpp"

namespace burin {

using namespace burin::core;   // scenes, marks, fields and the engine
using namespace burin::gcode;  // the planner and the writers
namespace {

struct Lcg {
  std::uint64_t s;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

// Uniform random segments up to 3 mm long on an A4-sized area.
std::vector<OrderItem> random_segments(std::size_t n) {
  Lcg r{42};
  std::vector<OrderItem> items;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a{r.next() * 200, r.next() * 287};
    const double t = r.next() * 6.283185307179586, l = r.next() * 3;
    items.push_back({a, {a.x + std::cos(t) * l, a.y + std::sin(t) * l}});
  }
  return items;
}

// Hatching-like: parallel strokes in rows (spacing scaled so n strokes cover the sheet), with
// jittered starts - what the engine emits on a large constant-direction shape.
std::vector<OrderItem> hatching_strokes(std::size_t n) {
  Lcg r{7};
  std::vector<OrderItem> items;
  const std::size_t per_row = std::size_t(std::sqrt(double(n) * 0.5)) + 1;
  const double len = 190.0 / double(per_row) * 0.8, spacing = 277.0 / (double(n) / double(per_row));
  for (std::size_t i = 0; i < n; ++i) {
    const double row = double(i / per_row), col = double(i % per_row);
    const Vec2 a{5 + col * 190.0 / double(per_row) + r.next() * 0.2 * len, 5 + row * spacing};
    items.push_back({a, {a.x + len, a.y + 0.2 * len}});
  }
  return items;
}

void run_ordering(benchmark::State& state, const std::vector<OrderItem>& items) {
  const Vec2 home{0, 0};
  const double greedy = travel_length(items, home, order_greedy(items, home));
  double improved = 0, improve_s = 0;
  ImproveReport report;
  for (auto _ : state) {
    auto order = order_greedy(items, home);
    const auto t0 = std::chrono::steady_clock::now();
    report = ImproveReport{};
    order = improve_order(items, home, std::move(order), ImproveOptions{}, &report);
    improve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    improved = travel_length(items, home, order);
    benchmark::DoNotOptimize(order.data());
  }
  state.counters["travel_ratio"] = improved / greedy;
  state.counters["greedy_mm"] = greedy;
  state.counters["improved_mm"] = improved;
  state.counters["improve_s"] = improve_s;
  state.counters["moves"] = double(report.two_opt_moves + report.or_opt_moves);
  state.counters["time_capped"] = report.time_capped ? 1 : 0;
  state.counters["budget_hit"] = report.budget_exhausted ? 1 : 0;
  state.counters["work_per_item"] = double(report.work) / double(items.size());
}

void BM_OrderRandomSegments(benchmark::State& state) {
  run_ordering(state, random_segments(std::size_t(state.range(0))));
}
BENCHMARK(BM_OrderRandomSegments)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_OrderHatchingStrokes(benchmark::State& state) {
  run_ordering(state, hatching_strokes(std::size_t(state.range(0))));
}
BENCHMARK(BM_OrderHatchingStrokes)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_GreedyOnly(benchmark::State& state) {
  const auto items = random_segments(std::size_t(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(order_greedy(items, {0, 0}).data());
}
BENCHMARK(BM_GreedyOnly)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// Whole plan_marks (passes, simplification, ordering) on n synthetic tapered marks.
void BM_PlanMarks(benchmark::State& state) {
  const auto items = hatching_strokes(std::size_t(state.range(0)));
  std::vector<Mark> marks;
  for (const OrderItem& it : items) {
    Mark m;
    for (int k = 0; k <= 8; ++k) {
      const double t = k / 8.0;
      const Vec2 p = it.start + (it.end - it.start) * t;
      m.points.push_back({p.x, p.y, 0.9 * std::sin(3.141592653589793 * t)});
    }
    marks.push_back(std::move(m));
  }
  const MachineProfile machine =
      load_machine_profile(BURIN_SOURCE_DIR "/configs/machines/generic-grbl-servo.toml");
  Plan plan;
  for (auto _ : state) plan = plan_marks(marks, machine, PlanOptions{});
  state.counters["pen_paths"] = double(plan.paths.size());
  state.counters["pen_up_m"] = plan.stats.pen_up_mm / 1000;
}
BENCHMARK(BM_PlanMarks)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(1);

// Real hatching from the engine: the A3 illustration scene, planned and written as G-code.
void BM_RealScene(benchmark::State& state) {
  const Scene scene = load_scene(BURIN_SOURCE_DIR "/configs/scenes/illustration-a3.json");
  const std::vector<Mark> marks = hatch_scene(scene, HatchOptions{});
  const MachineProfile machine =
      load_machine_profile(BURIN_SOURCE_DIR "/configs/machines/grbl-z-axis.toml");
  PlanOptions greedy_only;
  greedy_only.improve = false;
  const Plan greedy = plan_marks(marks, machine, greedy_only);
  const Placement a3 = unplaced(machine, machine.paper("A3"));
  Plan plan;
  for (auto _ : state) plan = plan_marks(marks, machine, PlanOptions{}, a3);
  const std::size_t bytes = byte_count(write_gcode(plan, machine));
  state.counters["marks"] = double(marks.size());
  state.counters["pen_paths"] = double(plan.paths.size());
  state.counters["travel_ratio"] = plan.stats.pen_up_mm / greedy.stats.pen_up_mm;
  state.counters["pen_down_m"] = plan.stats.pen_down_mm / 1000;
  state.counters["gcode_bytes_per_m"] = double(bytes) / (plan.stats.pen_down_mm / 1000);
  state.counters["est_minutes"] = plan.stats.estimated_seconds / 60;
}
BENCHMARK(BM_RealScene)->Unit(benchmark::kMillisecond)->Iterations(1);

// Real engine hatching at 10k+ marks: the A3 illustration with every spacing (and width and
// step) divided by range(0)/10, so the engine lays many more, finer marks.
void BM_RealSceneDense(benchmark::State& state) {
  Scene scene = load_scene(BURIN_SOURCE_DIR "/configs/scenes/illustration-a3.json");
  const double shrink = 10.0 / double(state.range(0));
  for (HatchingShape& s : scene.shapes) {
    for (double& v : s.spacing.values) v *= shrink;
    for (double& v : s.width.values) v *= shrink;
    s.step *= shrink;
  }
  const std::vector<Mark> marks = hatch_scene(scene, HatchOptions{});
  const MachineProfile machine =
      load_machine_profile(BURIN_SOURCE_DIR "/configs/machines/grbl-z-axis.toml");
  PlanOptions greedy_only;
  greedy_only.improve = false;
  const Plan greedy = plan_marks(marks, machine, greedy_only);
  const Placement a3 = unplaced(machine, machine.paper("A3"));
  Plan plan;
  for (auto _ : state) plan = plan_marks(marks, machine, PlanOptions{}, a3);
  const std::size_t bytes = byte_count(write_gcode(plan, machine));
  state.counters["marks"] = double(marks.size());
  state.counters["travel_ratio"] = plan.stats.pen_up_mm / greedy.stats.pen_up_mm;
  state.counters["gcode_bytes_per_m"] = double(bytes) / (plan.stats.pen_down_mm / 1000);
}
BENCHMARK(BM_RealSceneDense)->Arg(45)->Arg(140)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace burin

BENCHMARK_MAIN();
