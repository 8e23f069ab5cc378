// burin watch, save to preview (target <= 100 ms for configs/scenes/default.json): the real
// executable watches a copy of the scene; each iteration saves it and waits for the update
// line, so the time includes inotify's delivery and the preview written to disk.
// Counter cpu_ms: the CPU time burin reports for the update (the wall time minus waiting for a
// core on a busy machine).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void BM_WatchSaveToPreview(benchmark::State& state, const char* extension) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("burin-bench-watch-" + std::string(extension));
  fs::create_directories(dir);
  const std::string scene = (dir / "default.json").string();
  const std::string text = read_all(BURIN_SOURCE_DIR "/configs/scenes/default.json");
  std::ofstream(scene) << text;
  // --idle-exit: the watcher ends by itself 3 s after the last save, so pclose() returns.
  const std::string cmd = std::string("exec '") + BURIN_EXE + "' watch '" + scene + "' -o '" +
                          (dir / "preview.").string() + extension + "' -q --idle-exit 3";
  FILE* watcher = ::popen(cmd.c_str(), "r");
  char line[512];
  if (!watcher || !std::fgets(line, sizeof line, watcher)) {  // the start-up render
    state.SkipWithError("burin watch did not start");
    return;
  }
  double cpu_total = 0;
  for (auto _ : state) {
    std::ofstream(scene) << text;
    if (!std::fgets(line, sizeof line, watcher)) {
      state.SkipWithError("burin watch stopped");
      break;
    }
    const char* cpu = std::strstr(line, "(cpu ");
    if (!cpu) {
      state.SkipWithError(line);
      break;
    }
    cpu_total += std::atof(cpu + 5);
  }
  ::pclose(watcher);
  state.counters["cpu_ms"] = benchmark::Counter(
      cpu_total / double(std::max<benchmark::IterationCount>(state.iterations(), 1)));
  fs::remove_all(dir);
}

BENCHMARK_CAPTURE(BM_WatchSaveToPreview, default_png, "png")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_WatchSaveToPreview, default_svg, "svg")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(20);

}  // namespace

BENCHMARK_MAIN();
