#!/usr/bin/env bash
# The scalar-type measurement of docs/firmware.md: compiles the engine sources a second time with
# float as the scalar (tests/float_experiment/f32_shim.h: double spelled float, float literals),
# hatches every example scene with both and compares the marks (scripts/compare-marks.py).
# Needs a host build (build/ or $BURIN_BUILD_DIR) for libburin_core. Usage: scripts/float-experiment.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BURIN_BUILD_DIR:-$root/build}
cmake --build "$build" --target burin_core >/dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
F=$root/tests/float_experiment
for s in "$root"/core/src/engine/*.cpp "$F/hatch_f32.cpp"; do
  case $s in *job_reader.cpp) continue ;; esac  # reads doubles in place: no float form
  g++ -std=c++20 -O2 -fno-exceptions -fno-rtti -fsingle-precision-constant -include "$F/f32_shim.h" \
    -I"$root/base/include" -I"$root/core/include" -I"$F" -c "$s" -o "$out/$(basename "$s" .cpp).o"
done
g++ -std=c++20 -O2 -I"$root/base/include" -I"$root/core/include" -I"$F" "$F/main.cpp" "$out"/*.o \
  "$build/core/libburin_core.a" "$build/core/libburin_core_engine.a" "$build/base/libburin_base.a" \
  -lpugixml $(pkg-config --libs cairo) -lgmp -lmpfr -o "$out/float_experiment"
fails=0
for f in "$root"/configs/scenes/*.json "$root"/tests/data/firmware/square-50mm.json; do
  n=$(basename "$f" .json)
  "$out/float_experiment" "$f" "$out/$n.double.json" "$out/$n.float.json"
  if r=$(python3 "$root/scripts/compare-marks.py" "$out/$n.double.json" "$out/$n.float.json"); then
    echo "$n: $r"
  else
    echo "$n: FAILS 1e-3 mm: $r"; fails=$((fails + 1))
  fi
done
echo "float engine outside 1e-3 mm (or other counts) on $fails scenes"
