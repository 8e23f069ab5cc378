#!/usr/bin/env python3
"""Writes 50 x 50 mm test shapes for the firmware's RAM budget (docs/firmware.md, "RAM budget").

    python3 tests/firmware/make_50mm_shapes.py OUT_DIR

Each is one shape on a 50 x 50 grid (the paper's default for a shape that fills its canvas) with
spacing 1.5 mm where it is smallest, fields as a scene file types them (decimals) and barriers
of every kind: the issue's disc with a vortex field and a barrier, a source field that packs
marks towards its centre, a saddle, an annulus cut by spokes, a star with a zigzag barrier, a
square at 45 degrees, and fields computed by the recipe's ops (palettes of doubles in the job).
"""
import json
import math
import os
import sys

N = 50  # grid cells a side, 1 mm each
SIZE = 50.0


def tensor(dx, dy):
    n = math.hypot(dx, dy)
    if n == 0:
        dx, dy, n = 1.0, 0.0, 1.0
    x, y = dx / n, dy / n
    return [round(x * x, 6), round(x * y, 6), round(y * y, 6)]


def tensors(f):
    """Direction grid from f(x, y) -> (dx, dy) at the cell centres, row-major from the top."""
    out = []
    for r in range(N):
        for c in range(N):
            out.append(tensor(*f(c + 0.5, r + 0.5)))
    return {"cols": N, "rows": N, "tensors": out}


def grid(f, places=4):
    return {"cols": N, "rows": N,
            "values": [round(f(c + 0.5, r + 0.5), places) for r in range(N) for c in range(N)]}


def circle(cx, cy, r, n=144, start=0.0):
    return [[round(cx + r * math.cos(start + 2 * math.pi * i / n), 3),
             round(cy + r * math.sin(start + 2 * math.pi * i / n), 3)] for i in range(n)]


def square():
    return [[0, 0], [SIZE, 0], [SIZE, SIZE], [0, SIZE]]


def star(cx, cy, outer, inner, points=12):
    out = []
    for i in range(2 * points):
        r = outer if i % 2 == 0 else inner
        a = math.pi * i / points
        out.append([round(cx + r * math.cos(a), 3), round(cy + r * math.sin(a), 3)])
    return out


def shape(name, mask, **fields):
    s = {"name": name, "mask": mask, "bbox": [0, 0, SIZE, SIZE], "resolution": [N, N]}
    s.update(fields)
    return s


def vortex(x, y):
    return -(y - 25), x - 25


def source(x, y):
    return x - 25, y - 25


def saddle(x, y):
    # The eigenvectors of diag(1, -1) rotated: a saddle about the centre.
    return (x - 25), -(y - 25)


SHAPES = {
    # The case: a disc, a vortex field and a barrier.
    "disc-vortex-barrier": shape(
        "disc-vortex-barrier", [circle(25, 25, 25)], width=0.4, spacing=1.5,
        direction=tensors(vortex), barriers=[[[5, 25], [45, 25]]]),
    # Marks converge on the centre, where they end at d_test from each other: the most points.
    "disc-source-barriers": shape(
        "disc-source-barriers", [circle(25, 25, 25)],
        width=grid(lambda x, y: 0.2 + 0.006 * x), spacing=1.5, direction=tensors(source),
        barriers=[[[10, 40], [40, 40]],
                  {"curve": [[25, 3], [25, 20]], "splits": ["width"]},
                  {"curve": [[5, 15], [20, 10]], "taper": 2}]),
    "square-saddle-gradient": shape(
        "square-saddle-gradient", [square()],
        width=grid(lambda x, y: 0.2 + 0.3 * y / SIZE),
        spacing=grid(lambda x, y: 1.5 + 1.5 * x / SIZE), direction=tensors(saddle)),
    # Six spokes cut an annulus into cells: dead cells, secondary seeds, many barrier entries.
    "annulus-vortex-spokes": shape(
        "annulus-vortex-spokes", [circle(25, 25, 25), circle(25, 25, 8, 72)], width=0.3,
        spacing=1.5, direction=tensors(vortex),
        barriers=[[[round(25 + 6 * math.cos(a), 3), round(25 + 6 * math.sin(a), 3)],
                   [round(25 + 27 * math.cos(a), 3), round(25 + 27 * math.sin(a), 3)]]
                  for a in (math.pi * k / 3 + 0.1 for k in range(6))]),
    "star-zigzag": shape(
        "star-zigzag", [star(25, 25, 25, 14)], width=0.5, spacing=1.5, direction=30,
        barriers=[[[2 + 4.6 * i, 20 + (6 if i % 2 else 0)] for i in range(11)]]),
    "square-45": shape("square-45", [square()], width=0.4, spacing=1.5, direction=45),
    # Fields the recipe computes: no decimals, but few distinct doubles (palette codings).
    "disc-ops-vortex": shape(
        "disc-ops-vortex", [circle(25, 25, 25)], width=0.4, spacing=1.5, direction=0,
        ops=[{"op": "fill", "field": "direction", "kind": "radial", "mode": "vortex",
              "alphas": [1, 1], "stroke": [[25, 25], [50, 25]]},
             {"op": "fill", "field": "width", "kind": "linear", "values": [0.2, 0.6],
              "start": [0, 0], "end": [50, 0]},
             {"op": "barrier", "curve": [[5, 25], [45, 25]]}]),
}


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_50mm_shapes.py OUT_DIR")
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for name, s in SHAPES.items():
        scene = {"burin": 1, "canvas": {"width": SIZE, "height": SIZE}, "shapes": [s]}
        with open(os.path.join(out, name + ".json"), "w") as f:
            json.dump(scene, f, separators=(",", ":"))
            f.write("\n")


main()
