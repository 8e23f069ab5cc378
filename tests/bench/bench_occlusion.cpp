// Cost of knock-out by paint order (docs/scene-format.md, "Occlusion") when a scene is loaded: the
// A3 illustration read from memory with "occlusion" at its default and with "none" (the difference
// is the CGAL work).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "burin/base/text_file.hpp"
#include "burin/core/scene_io.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace {

using namespace burin;

std::string illustration(bool occlusion) {
  std::string text = read_text_file(BURIN_SOURCE_DIR "/configs/scenes/illustration-a3.json");
  if (!occlusion) text.insert(text.find('{') + 1, R"("occlusion":"none",)");
  return text;
}

void load(benchmark::State& state, bool occlusion) {
  const std::string text = illustration(occlusion);
  std::size_t curves = 0;
  for (auto _ : state) {
    const Scene scene = parse_scene_json(text, "illustration-a3.json");
    curves = 0;
    for (const HatchingShape& s : scene.shapes) curves += s.mask.size();
    benchmark::DoNotOptimize(curves);
  }
  state.counters["mask_curves"] = double(curves);
}

void BM_LoadIllustrationA3PaintOrder(benchmark::State& state) {
  load(state, true);
}
void BM_LoadIllustrationA3NoOcclusion(benchmark::State& state) {
  load(state, false);
}

BENCHMARK(BM_LoadIllustrationA3PaintOrder)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadIllustrationA3NoOcclusion)->Unit(benchmark::kMillisecond);

// n squares of 2 mm on a square lattice of pitch `pitch` mm: 3 = disjoint, 1.5 = each
// overlapping its eight neighbours (the cost of an SVG with thousands of layers).
std::string lattice(int n, double pitch, bool occlusion) {
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  std::string text = R"({"burin":1,"canvas":{"width":)" + std::to_string(side * pitch + 2) +
                     R"(,"height":)" + std::to_string(side * pitch + 2) + "}," +
                     (occlusion ? "" : R"("occlusion":"none",)") + R"("shapes":[)";
  for (int i = 0; i < n; ++i) {
    const double x = (i % side) * pitch, y = (i / side) * pitch;
    char shape[320];
    std::snprintf(shape, sizeof shape,
                  R"(%s{"name":"s%d","mask":[[[%g,%g],[%g,%g],[%g,%g],[%g,%g]]],)"
                  R"("width":0.3,"spacing":1,"direction":30})",
                  i ? "," : "", i, x, y, x + 2, y, x + 2, y + 2, x, y + 2);
    text += shape;
  }
  return text + "]}";
}

void load_lattice(benchmark::State& state, double pitch, bool occlusion) {
  const std::string text = lattice(static_cast<int>(state.range(0)), pitch, occlusion);
  for (auto _ : state) {
    const Scene scene = parse_scene_json(text, "lattice.json");
    benchmark::DoNotOptimize(scene.shapes.size());
  }
  state.counters["shapes"] = double(state.range(0));
}

void BM_LoadDisjointPaintOrder(benchmark::State& state) {
  load_lattice(state, 3, true);
}
void BM_LoadDisjointNoOcclusion(benchmark::State& state) {
  load_lattice(state, 3, false);
}
void BM_LoadOverlappingPaintOrder(benchmark::State& state) {
  load_lattice(state, 1.5, true);
}

BENCHMARK(BM_LoadDisjointPaintOrder)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadDisjointNoOcclusion)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadOverlappingPaintOrder)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
