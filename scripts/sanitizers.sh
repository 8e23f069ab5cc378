#!/usr/bin/env bash
# The suites under the sanitizers: AddressSanitizer + UndefinedBehaviorSanitizer (preset
# "sanitizers", build-asan/: core, gcode, sim, plotter, cli, whose tests run the sanitized
# burin executable) and ThreadSanitizer (preset "tsan", build-tsan/: the thread suite, the
# emulator's device thread and the streamers). Usage: scripts/sanitizers.sh [asan|tsan]
set -euo pipefail
cd "$(dirname "$0")/.."
which=${1:-all}

# Runs "name binary [gtest args...]" entries side by side (2 cores: the stage's wall time is the
# longest suite's, not their sum), each with its own log, printed whole when it fails.
run_side_by_side() {
  local pids=() logs=() status=0
  while [ $# -gt 0 ]; do
    local name=$1 binary=$2 filter=$3 env=$4
    shift 4
    local log=${binary%/*}/../$name.log
    env $env "$binary" --gtest_brief=1 --gtest_filter="$filter" >"$log" 2>&1 &
    pids+=($!) logs+=("$log")
  done
  for i in "${!pids[@]}"; do
    if wait "${pids[$i]}"; then
      grep -E '^\[  PASSED  \]' "${logs[$i]}" | sed "s|^|${logs[$i]}: |"
    else
      echo "!! ${logs[$i]} failed:"; cat "${logs[$i]}"; status=1
    fi
  done
  return $status
}

asan() {
  cmake --preset sanitizers >/dev/null
  cmake --build build-asan -j"$(nproc)" --target test_core test_gcode test_sim test_plotter test_cli
  local env="ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1"
  # Left out, for time only: the tone suite's ramp and photographs and the any-drawing tone
  # table hatch whole sheets several times (minutes each at -O0); the constant patches, the
  # model tests and the small drawings run the same code. The flow matrix runs every profile x
  # flow mode at full size (about 10 minutes here); its GRBL, HP-GL and EBB streamers run in
  # the plotter suite's own tests. Left out because they measure memory, which ASan's shadow
  # and quarantine inflate: the cli bounds tests (peak RSS against a limit) and the refused
  # engine arena (an address-space ulimit, under which ASan cannot start).
  run_side_by_side \
    asan-core build-asan/tests/test_core '-Tone.RampAcrossA4IsMatchedAndMonotone:*TonePhoto*' "$env" \
    asan-gcode build-asan/tests/test_gcode '*' "$env" \
    asan-sim build-asan/tests/test_sim '*' "$env" \
    asan-plotter build-asan/tests/test_plotter '-*FlowMatrix*' "$env" \
    asan-cli build-asan/tests/test_cli '-BoundsCli.*:HatchCli.RefusedEngineMemoryNamesTheShapeAndTheSize' "$env"
}

tsan() {
  cmake --preset tsan >/dev/null
  cmake --build build-tsan -j"$(nproc)" --target test_threads
  # halt_on_error: the first race fails the run with its two stacks.
  run_side_by_side \
    tsan-threads build-tsan/tests/test_threads '*' "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1"
}

case $which in
  asan) asan ;;
  tsan) tsan ;;
  all) asan && tsan ;;
  *) echo "usage: $0 [asan|tsan]" >&2; exit 2 ;;
esac
