// Streaming throughput against the simulator on a pty (docs/streaming.md, "Throughput"). Release
// build:
//   scripts/bench.sh stream
// Counters: bytes_per_s (job bytes / time from the first job byte to the last ok), link_fraction
// (of 11,520 bytes/s at 115200 baud), ratio_vs_simple (character counting / send-response with a 4
// ms answer latency, measured in the same iteration), planner_underruns (simulated planner ran
// empty mid-job).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "burin/machine/profile.hpp"
#include "burin/plotter/grbl_streamer.hpp"
#include "burin/plotter/port.hpp"
#include "burin/sim/emulator.hpp"

namespace {

namespace bp = burin::plotter;

burin::MachineProfile machine() {
  return burin::load_machine_profile(std::string(BURIN_SOURCE_DIR) +
                                     "/configs/machines/generic-grbl-servo.toml");
}

// A dense job: pen down, then `segments` moves of `step` mm along a zigzag at `feed`.
std::vector<burin::machine::OutputLine> dense_job(int segments, double step, int feed) {
  std::vector<burin::machine::OutputLine> lines = {
      {"G21", -1}, {"G90", -1}, {"G0 X10 Y10", 0}, {"M3 S1000", 0}, {"G4 P0.15", 0}};
  double x = 10, y = 10, dir = 1;
  for (int i = 0; i < segments; ++i) {
    x += dir * step;
    if (x > 150 || x < 10) {
      dir = -dir;
      y += 0.5;
    }
    char b[64];
    std::snprintf(b, sizeof b, "G1 X%.3f Y%.3f%s", x, y + 0.05 * std::sin(double(i) * 0.7),
                  i == 0 ? (" F" + std::to_string(feed)).c_str() : "");
    lines.push_back({b, 0});
  }
  lines.push_back({"M5", -1});
  lines.push_back({"G4 P0.15", -1});
  return lines;
}

struct Run {
  bp::StreamReport report;
  burin::sim::EmulatorStats stats;
};

Run stream(const std::vector<burin::machine::OutputLine>& job, bp::GrblProtocol protocol,
           int latency_ms, double speed) {
  const burin::MachineProfile m = machine();
  burin::sim::EmulatorOptions o;
  o.baud = 115200;
  o.speed = speed;
  o.faults.latency_ms = latency_ms;
  auto emu = burin::sim::Emulator::start(m, o);
  bp::OpenResult port = bp::open_port({emu->device_path(), 115200});
  if (!port.port) return {};
  bp::GrblOptions g;
  g.protocol = protocol;
  Run r;
  r.report = bp::stream_grbl(*port.port, job, g, {});
  r.stats = emu->stats();
  return r;
}

double rate(const bp::StreamReport& r) {
  return r.stream_seconds > 0 ? double(r.bytes_sent) / r.stream_seconds : 0;
}

void BM_CharacterCounting115200(benchmark::State& state) {
  const auto job = dense_job(1500, 0.2, 3000);
  for (auto _ : state) {
    const Run r = stream(job, bp::GrblProtocol::character_counting, 0, 0);
    if (r.report.status != bp::StreamStatus::ok) state.SkipWithError(r.report.message.c_str());
    state.counters["bytes_per_s"] = rate(r.report);
    state.counters["link_fraction"] = rate(r.report) / 11520.0;
    state.counters["bytes_lost"] = double(r.stats.bytes_lost);
  }
}
BENCHMARK(BM_CharacterCounting115200)->Iterations(1)->Unit(benchmark::kSecond);

void BM_CountingVsSendResponseLatency4(benchmark::State& state) {
  const auto job = dense_job(700, 0.2, 3000);
  for (auto _ : state) {
    const Run counting = stream(job, bp::GrblProtocol::character_counting, 4, 0);
    const Run simple = stream(job, bp::GrblProtocol::send_response, 4, 0);
    if (counting.report.status != bp::StreamStatus::ok ||
        simple.report.status != bp::StreamStatus::ok)
      state.SkipWithError("stream failed");
    state.counters["counting_bytes_per_s"] = rate(counting.report);
    state.counters["simple_bytes_per_s"] = rate(simple.report);
    state.counters["ratio_vs_simple"] =
        rate(simple.report) > 0 ? rate(counting.report) / rate(simple.report) : 0;
  }
}
BENCHMARK(BM_CountingVsSendResponseLatency4)->Iterations(1)->Unit(benchmark::kSecond);

void BM_PlannerUnderrunsF3000Segments0p2(benchmark::State& state) {
  const auto job = dense_job(1250, 0.2, 3000);  // 250 mm at 50 mm/s: about 5 s real time
  for (auto _ : state) {
    const Run r = stream(job, bp::GrblProtocol::character_counting, 0, 1.0);
    if (r.report.status != bp::StreamStatus::ok) state.SkipWithError(r.report.message.c_str());
    state.counters["planner_underruns"] = double(r.stats.planner_underruns);
    state.counters["max_planner_blocks"] = r.stats.max_planner_blocks;
    state.counters["seconds"] = r.report.seconds;
  }
}
BENCHMARK(BM_PlannerUnderrunsF3000Segments0p2)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
