#!/usr/bin/env python3
"""Compares two marks JSON files (docs/firmware.md, "Same marks as the host"): the same marks in
the same order, each with the same shape, point count and passes_follow_width, every x, y and
width within a tolerance (mm). Prints the largest difference; exits 1 on a mismatch, 2 on
unreadable input."""
import json
import sys


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)["marks"]
    except (OSError, ValueError, KeyError) as e:
        print(f"{path}: not a marks JSON file ({e})", file=sys.stderr)
        sys.exit(2)


def main():
    if len(sys.argv) not in (3, 4):
        print("usage: compare-marks.py HOST.json MCU.json [TOLERANCE_MM=1e-3]", file=sys.stderr)
        sys.exit(2)
    a, b = load(sys.argv[1]), load(sys.argv[2])
    tol = float(sys.argv[3]) if len(sys.argv) == 4 else 1e-3
    if len(a) != len(b):
        print(f"mark count differs: {len(a)} vs {len(b)}")
        sys.exit(1)
    worst, points = 0.0, 0
    for i, (ma, mb) in enumerate(zip(a, b)):
        if ma["shape"] != mb["shape"] or len(ma["points"]) != len(mb["points"]):
            print(f"mark {i}: shape/point count differ: {ma['shape']} {len(ma['points'])} vs "
                  f"{mb['shape']} {len(mb['points'])}")
            sys.exit(1)
        # A tone shape's marks say their passes follow the width (docs/tone.md); absent: false.
        fa, fb = (m.get("passes_follow_width", False) for m in (ma, mb))
        if fa != fb:
            print(f"mark {i}: passes_follow_width differs: {fa} vs {fb}")
            sys.exit(1)
        for pa, pb in zip(ma["points"], mb["points"]):
            worst = max(worst, *(abs(u - v) for u, v in zip(pa, pb)))
            points += 1
    print(f"{len(a)} marks, {points} points, largest difference {worst:.3g} mm "
          f"(tolerance {tol:g} mm)")
    sys.exit(0 if worst <= tol else 1)


main()
