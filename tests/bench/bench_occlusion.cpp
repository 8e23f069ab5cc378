// Cost of knock-out by paint order (issue 16) when a scene is loaded: the A3 illustration read
// from memory with "occlusion" at its default and with "none" (the difference is the CGAL work).
#include <benchmark/benchmark.h>

#include <string>

#include "burin/base/text_file.hpp"
#include "burin/core/scene_io.hpp"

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

}  // namespace

BENCHMARK_MAIN();
