#!/usr/bin/env bash
# The firmware's translation units (firmware/src/*.cpp and the engine, core/src/engine/*.cpp)
# must reach no host-only header: none of the standard containers and wrappers that allocate
# (<vector>, <string>, <functional>, <map>, <memory>, ...) and none of burin's host headers
# (scene.hpp, hatch.hpp, mark.hpp, grid.hpp, geometry.hpp, shape_view_host.hpp). Each unit's
# header list comes from the firmware's own cross compiler (arm-none-eabi-g++ -M, the flags of
# firmware/cmake/arm-none-eabi.cmake). Prints each offending unit with the chain to the header.
#   scripts/check-freestanding.sh [EXTRA_UNIT.cpp ...]   (extra units are checked too)
set -euo pipefail
cd "$(dirname "$0")/.."
cxx=${BURIN_FW_CXX:-arm-none-eabi-g++}
command -v "$cxx" >/dev/null || { echo "$0: $cxx not found (scripts/install-deps.sh)" >&2; exit 2; }
flags=(-std=c++20 -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -fno-exceptions
  -fno-rtti -Ibase/include -Icore/include -Igcode/include -Ifirmware/src
  -DBURIN_FW_JOB_BYTES=1024 -DBURIN_FW_ARENA_BYTES=1024)
std_forbidden='vector|string|functional|map|unordered_map|set|list|deque|memory|iostream|sstream|fstream|regex|thread|mutex'
own_forbidden='scene|hatch|mark|grid|geometry|shape_view_host|fields|ops|svg_import|scene_io'
bad=0 units=0
for unit in firmware/src/*.cpp core/src/engine/*.cpp "$@"; do
  units=$((units + 1))
  # -H prints every header with its depth as dots, in inclusion order, on stderr.
  trace=$("$cxx" "${flags[@]}" -H -fsyntax-only "$unit" 2>&1 >/dev/null | grep -E '^\.+ ' || true)
  hits=$(printf '%s\n' "$trace" | grep -nE "/($std_forbidden)\$|/burin/[a-z]+/($own_forbidden)\.hpp\$" || true)
  [ -z "$hits" ] && continue
  bad=$((bad + 1))
  first=$(printf '%s\n' "$hits" | head -1 | cut -d: -f1)
  echo "$unit reaches a host-only header:"
  # The chain: the nearest shallower line above the hit, for each depth.
  printf '%s\n' "$trace" | head -n "$first" | awk '
    { d = index($0, " ") - 1; line[d] = $2; for (k = d + 1; k < 64; k++) delete line[k]; last = d }
    END { for (k = 1; k <= last; k++) if (k in line) printf "  %*s%s\n", 2 * (k - 1), "", line[k] }'
done
if [ "$bad" -gt 0 ]; then
  echo "$bad of $units firmware units are not freestanding"
  exit 1
fi
echo "all $units firmware units are freestanding"
