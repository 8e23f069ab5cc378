#!/usr/bin/env bash
# Builds the benchmarks in Release and runs them all (or those matching $1, e.g. "engine").
# Speed is measured here, never in unit tests. Results: out/bench/<name>.json and the console.
# bench_process is the whole-process row: `burin hatch` on the engine benchmark's square
# (tests/data/scenes/bench-square-1000.json) writing marks JSON / SVG, to set beside
# bench_engine's BM_Square1000Diagonal ("./scripts/bench.sh process", "... engine").
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DBURIN_BENCHMARKS=ON >/dev/null
cmake --build build-bench -j"$(nproc)"
mkdir -p out/bench
for exe in build-bench/tests/bench/bench_*; do
  name=$(basename "$exe")
  [[ -n "${1:-}" && "$name" != *"$1"* ]] && continue
  echo "== $name"
  "$exe" --benchmark_out="out/bench/$name.json" --benchmark_out_format=json
done
