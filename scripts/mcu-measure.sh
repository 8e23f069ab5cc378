#!/usr/bin/env bash
# The per-scene figures of docs/firmware.md: every example scene (and the 50 mm test shape) on
# the firmware under QEMU, with ram, instructions and the comparison with the host's marks.
# Needs build/cli/burin and build-fw/burin_fw.elf (scripts/mcu.sh builds both).
# Usage: scripts/mcu-measure.sh [OUT_DIR]   (one folder per scene with job, reply and marks)
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
burin=${BURIN_BUILD_DIR:-$root/build}/cli/burin
fw=${BURIN_FW_BUILD_DIR:-$root/build-fw}/burin_fw.elf
out=${1:-$(mktemp -d)}
for f in "$root"/configs/scenes/*.json "$root"/tests/data/firmware/square-50mm.json; do
  n=$(basename "$f" .json) d=$out/$n
  mkdir -p "$d"
  "$burin" pack "$f" -o "$d/job.bin" && "$burin" hatch "$f" -o "$d/host.json" -q || continue
  s=$(date +%s)
  bash "$root/scripts/qemu-fw.sh" "$fw" "$d/job.bin" "$d/reply.bin"
  rc=$?
  echo "== $n (qemu rc $rc, $(($(date +%s) - s)) s wall, job $(stat -c %s "$d/job.bin") bytes)"
  "$burin" unpack "$d/reply.bin" --job "$d/job.bin" -o "$d/mcu.json" --icount-shift 0 2>&1 &&
    python3 "$root/scripts/compare-marks.py" "$d/host.json" "$d/mcu.json"
done
