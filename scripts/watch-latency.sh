#!/usr/bin/env bash
# Save-to-preview latency of `burin watch` (docs/inkscape.md): saves a copy of a scene N times,
# half a second apart, and reports the min and median of the per-update times burin watch
# prints (from the save being seen to the preview written).
# Usage: scripts/watch-latency.sh [SCENE] [N] [png|svg]   BURIN=path (default build/cli/burin)
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-configs/scenes/default.json}
n=${2:-20}
ext=${3:-png}
burin=${BURIN:-build/cli/burin}
tmp=$(mktemp -d)
trap 'kill "$pid" 2>/dev/null || true; rm -rf "$tmp"' EXIT
cp "$scene" "$tmp/scene.${scene##*.}"
"$burin" watch "$tmp/scene.${scene##*.}" -o "$tmp/preview.$ext" --count $((n + 1)) -q \
  >"$tmp/log" &
pid=$!
until [ -s "$tmp/log" ]; do sleep 0.1; done  # the first render, before any save
for _ in $(seq "$n"); do
  sleep 0.5
  cp "$scene" "$tmp/scene.${scene##*.}"
done
wait "$pid"
# Update 1 is the start-up render; the rest followed a save. Wall time and CPU time.
summary() {  # FIELD LABEL
  grep -o 'update [0-9]*: [0-9.]* ms (cpu [0-9.]* ms)' "$tmp/log" | awk -v f="$1" 'NR > 1 {
    gsub(/[()]/, ""); print $f }' | sort -n | awk -v what="$2" '{ t[NR] = $1 } END {
    printf "  %s: %d saves, min %.1f ms, median %.1f ms, max %.1f ms\n", what, NR, t[1],
      (NR % 2 ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2), t[NR] }'
}
echo "$scene -> preview.$ext:"
summary 3 "save to preview (wall)"
summary 6 "CPU time per update   "
