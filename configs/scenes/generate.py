#!/usr/bin/env python3
"""Writes the engine's example scenes (scene JSON v1) into this folder.

Run from anywhere: python3 configs/scenes/generate.py. The scenes reproduce the situations of
the paper's figures (2, 21, 23-25, 27, 33), the README's default, the A3 benchmark scene and the
occlusion example (docs/scene-format.md).
Fields that vary are written as grids computed here from a formula per cell centre.
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def tensor(dx, dy):
    n = math.hypot(dx, dy)
    x, y = dx / n, dy / n
    return [round(x * x, 6), round(x * y, 6), round(y * y, 6)]


def deg(a):
    """Degrees counter-clockwise as seen on the page (y down)."""
    r = math.radians(a)
    return math.cos(r), -math.sin(r)


def centres(bbox, cols, rows):
    x0, y0, x1, y1 = bbox
    cw, ch = (x1 - x0) / cols, (y1 - y0) / rows
    for r in range(rows):
        for c in range(cols):
            yield x0 + (c + 0.5) * cw, y0 + (r + 0.5) * ch


def scalar_grid(bbox, res, f):
    cols, rows = res
    return {"cols": cols, "rows": rows,
            "values": [round(f(x, y), 4) for x, y in centres(bbox, cols, rows)]}


def tensor_grid(bbox, res, f):
    cols, rows = res
    return {"cols": cols, "rows": rows,
            "tensors": [tensor(*f(x, y)) for x, y in centres(bbox, cols, rows)]}


def circle(cx, cy, r, n=72, squash=1.0, phase=0.0):
    return [[round(cx + r * math.cos(phase + 2 * math.pi * i / n), 3),
             round(cy + squash * r * math.sin(phase + 2 * math.pi * i / n), 3)] for i in range(n)]


def blob(cx, cy, r, n=90, wobble=0.18, lobes=3, phase=0.0):
    pts = []
    for i in range(n):
        a = 2 * math.pi * i / n
        rr = r * (1 + wobble * math.sin(lobes * a + phase))
        pts.append([round(cx + rr * math.cos(a), 3), round(cy + rr * math.sin(a), 3)])
    return pts


def rect(x0, y0, x1, y1):
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def bbox_of(curves):
    xs = [p[0] for c in curves for p in c]
    ys = [p[1] for c in curves for p in c]
    return [min(xs), min(ys), max(xs), max(ys)]


def side(a, b, x, y):
    """> 0 left of the directed polyline segment a->b (page coordinates)."""
    return (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])


def write(name, canvas, shapes):
    doc = {"burin": 1, "canvas": {"width": canvas[0], "height": canvas[1]}, "shapes": shapes}
    with open(os.path.join(HERE, name), "w") as f:
        json.dump(doc, f, separators=(",", ":"))
        f.write("\n")


def fig02():
    mask = [blob(50, 50, 38, lobes=3, wobble=0.15)]
    write("fig02-mask.json", (100, 100),
          [{"name": "blob", "mask": mask, "width": 0.35, "spacing": 1.6, "direction": 35}])
    # The same mask with a barrier: each side gets its own direction.
    bar = [[8, 62], [35, 48], [60, 52], [92, 36]]
    bb = bbox_of(mask)
    res = [40, 40]

    def d(x, y):
        below = y > 62 + (x - 8) * (36 - 62) / 84
        return deg(-30) if below else deg(40)
    write("fig02-barrier.json", (100, 100),
          [{"name": "blob", "mask": mask, "barriers": [bar], "bbox": bb, "resolution": res,
            "width": 0.35, "spacing": 1.6, "direction": tensor_grid(bb, res, d)}])


def fig21():
    # Directions fanning out from a point below the square: neighbours converge upwards and
    # taper to nothing where they come within d_test of each other.
    bb = [0, 0, 100, 100]
    res = [50, 50]
    write("fig21-taper.json", (100, 100),
          [{"name": "fan", "mask": [rect(0, 0, 100, 100)], "resolution": res,
            "width": scalar_grid(bb, res, lambda x, y: 0.3 + 0.5 * (1 - y / 100)),
            "spacing": 2.5,
            "direction": tensor_grid(bb, res, lambda x, y: (x - 50, y + 40))}])


def fig23():
    # Lines on both sides of a diagonal barrier meet it at a glancing angle: they must run up to
    # the barrier without tapering because of the marks on its far side.
    bb = [0, 0, 100, 100]
    write("fig23-occupancy-barrier.json", (100, 100),
          [{"name": "glancing", "mask": [rect(0, 0, 100, 100)],
            "barriers": [[[0, 100], [100, 0]]], "width": 0.35, "spacing": 2.0,
            "direction": -30}])


def fig24():
    # Coarse grid (10 x 10) so interpolation near the barrier matters; the dead cells on the
    # barrier hold values of neither side.
    bb = [0, 0, 100, 100]
    res = [10, 10]
    bar = [[0, 38], [100, 62]]

    def d(x, y):
        s = side(bar[0], bar[1], x, y)
        if abs(s) / 104 < 6:  # the cells the barrier passes through: out-of-date data
            return deg(45)
        return deg(0) if s < 0 else deg(90)
    write("fig24-interpolation.json", (100, 100),
          [{"name": "coarse", "mask": [rect(0, 0, 100, 100)], "barriers": [bar],
            "resolution": res, "width": 0.35, "spacing": 2.0,
            "direction": tensor_grid(bb, res, d)}])


def fig25():
    bb = [0, 0, 100, 100]
    res = [20, 20]

    def d(x, y):
        if 45 <= y <= 55:  # the dead row: stale values, pointing the wrong way
            return deg(135)
        return deg(10) if y < 50 else deg(80)
    write("fig25-leak.json", (100, 100),
          [{"name": "two-fields", "mask": [rect(0, 0, 100, 100)], "barriers": [[[0, 50], [100, 50]]],
            "resolution": res, "width": 0.35, "spacing": 2.0,
            "direction": tensor_grid(bb, res, d)}])


def fig27():
    # Barriers closer together than a cell leave strips whose four surrounding cells are all
    # disqualified (indeterminate space); only secondary seeds can start marks there.
    bb = [0, 0, 100, 100]
    bars = [[[10, 30], [90, 34]], [[10, 37], [90, 41]], [[10, 44], [90, 48]],
            [[30, 60], [30, 95]], [[36, 60], [36, 95]], [[42, 60], [42, 95]]]
    write("fig27-secondary-seeds.json", (100, 100),
          [{"name": "strips", "mask": [rect(0, 0, 100, 100)], "barriers": bars,
            "resolution": [8, 8], "width": 0.3, "spacing": 1.8, "direction": 20}])


def fig33():
    bb = [0, 0, 100, 100]
    res = [50, 50]
    write("fig33-spacing-constant.json", (100, 100),
          [{"name": "constant", "mask": [rect(0, 0, 100, 100)], "width": 0.3, "spacing": 2.0,
            "direction": 30}])
    write("fig33-spacing-gradient.json", (100, 100),
          [{"name": "gradient", "mask": [rect(0, 0, 100, 100)], "resolution": res,
            "width": 0.3, "spacing": scalar_grid(bb, res, lambda x, y: 1.0 + 3.0 * y / 100),
            "direction": 0}])
    write("fig33-spacing-complex.json", (100, 100),
          [{"name": "complex", "mask": [rect(0, 0, 100, 100)], "resolution": res,
            "width": 0.3,
            "spacing": scalar_grid(bb, res, lambda x, y: 1.2 + 2.0 * (x + y) / 200),
            "direction": tensor_grid(bb, res, lambda x, y: deg(20 + 50 * math.sin(x / 30) * y / 100))}])


def default():
    # A5: a sphere-like disc with curved hatching and a cast shadow, split by a barrier.
    disc = circle(74, 80, 46, n=120)
    bb = bbox_of([disc])
    res = [30, 30]
    shadow = circle(80, 160, 52, n=120, squash=0.28)
    sbb = bbox_of([shadow])
    bar = [[28, 72], [60, 86], [90, 82], [120, 66]]

    def disc_dir(x, y):
        below = y > 72 + (x - 28) * (86 - 72) / 32 if x < 60 else y > 86 + (x - 60) * (82 - 86) / 30 \
            if x < 90 else y > 82 + (x - 90) * (66 - 82) / 30
        if below:  # lower half: arcs around the lit point
            return (-(y - 60), x - 60)
        return deg(-25)
    write("default.json", (148, 210), [
        {"name": "sphere", "mask": [disc], "barriers": [bar], "bbox": bb, "resolution": res,
         "width": scalar_grid(bb, res, lambda x, y: 0.15 + 0.5 * min(1, math.hypot(x - 60, y - 60) / 60)),
         "spacing": 2.2, "direction": tensor_grid(bb, res, disc_dir)},
        {"name": "shadow", "pen": 1, "mask": [shadow], "bbox": sbb, "resolution": [30, 10],
         "width": scalar_grid(sbb, [30, 10], lambda x, y: 0.1 + 0.5 * max(0, 1 - abs(x - 80) / 52)),
         "spacing": 1.8, "direction": 10}])


DENSER = 0.87  # illustration-a3 spacing factor, see add()


def illustration_a3():
    # Eight shapes over A3 (297 x 420 mm), about 3,500 marks: the scale of the paper's "Breeze".
    # Later shapes cover earlier ones (the default paint-order occlusion).
    shapes = []

    def add(name, mask, spacing, width, direction, barriers=None, res=None):
        bb = bbox_of(mask)
        s = {"name": name, "mask": mask, "bbox": bb}
        if res:
            s["resolution"] = res
        if barriers:
            s["barriers"] = barriers
        s["spacing"] = spacing(bb, res) if callable(spacing) else spacing
        # Occlusion hides about an eighth of the page's overlapping hatching; a denser spacing
        # keeps the scene at the benchmark's ~3,500 marks (tests/core/test_engine_scenes.cpp).
        if isinstance(s["spacing"], dict):
            s["spacing"]["values"] = [round(v * DENSER, 4) for v in s["spacing"]["values"]]
        else:
            s["spacing"] = round(s["spacing"] * DENSER, 4)
        s["width"] = width(bb, res) if callable(width) else width
        s["direction"] = direction(bb, res) if callable(direction) else direction
        shapes.append(s)

    def wavy(base, amp, sx, sy):
        return lambda bb, res: tensor_grid(
            bb, res, lambda x, y: deg(base + amp * math.sin(x / sx) * math.cos(y / sy)))

    add("sky", [rect(10, 10, 287, 150)], 1.08, 0.25, wavy(5, 60, 6, 5), res=[80, 40])
    add("sun", [circle(220, 70, 38, n=90)], 1.62, 0.25,
        lambda bb, res: tensor_grid(bb, res, lambda x, y: (-(y - 70), x - 220)), res=[24, 24])
    add("hill-far", [[[10, 150], [80, 110], [160, 135], [230, 100], [287, 125], [287, 230], [10, 230]]],
        1.08, 0.3, wavy(-12, 60, 5, 5), res=[80, 36])
    add("hill-near",
        [[[10, 230], [70, 190], [150, 215], [220, 180], [287, 200], [287, 330], [10, 330]]],
        lambda bb, res: scalar_grid(bb, res, lambda x, y: 1.44 + 1.8 * (y - bb[1]) / (bb[3] - bb[1])),
        lambda bb, res: scalar_grid(bb, res, lambda x, y: 0.5 - 0.3 * (y - bb[1]) / (bb[3] - bb[1])),
        wavy(15, 60, 5, 5),
        barriers=[[[60, 330], [120, 260], [200, 240]]], res=[80, 40])
    # Paint order (docs/scene-format.md, "Occlusion"): the ground is painted before the lake,
    # the tree and the rock, which knock their outlines out of it; the sun sets behind the far
    # hill and every hill cuts the sky.
    add("ground", [rect(10, 330, 287, 410)], 0.9, 0.25, wavy(90, 60, 4, 4), res=[90, 24])
    add("lake", [circle(120, 370, 70, n=120, squash=0.45)], 1.44, 0.25, 0)
    add("tree", [blob(60, 300, 32, lobes=5, wobble=0.2)], 1.35, 0.3,
        lambda bb, res: tensor_grid(bb, res, lambda x, y: (x - 60, y - 300 + 0.01)), res=[20, 20])
    add("rock", [[[200, 345], [240, 320], [280, 340], [285, 400], [205, 405]]], 1.53, 0.45, 60,
        barriers=[[[240, 320], [245, 405]]])
    write("illustration-a3.json", (297, 420), shapes)


def occlusion():
    # Paint order (docs/scene-format.md, "Occlusion"): a sun with a 1 mm halo over a sky, a ring
    # whose hole shows the sky through, and a haze on top that does not occlude.
    sky = rect(10, 10, 140, 110)
    sun = circle(100, 45, 22, n=96)
    ring = [circle(40, 70, 24, n=96), circle(40, 70, 10, n=96)]
    haze = rect(10, 85, 140, 110)
    write("occlusion.json", (150, 120), [
        {"name": "sky", "mask": [sky], "width": 0.3, "spacing": 1.2, "direction": 5},
        {"name": "sun", "mask": [sun], "width": 0.3, "spacing": 1.4, "direction": 90, "halo": 1.0},
        {"name": "ring", "mask": ring, "width": 0.3, "spacing": 1.4, "direction": -45},
        {"name": "haze", "mask": [haze], "occludes": False, "width": 0.2, "spacing": 2.5,
         "direction": -20}])


def open_ends():
    # Barriers that do what the paper's Section 8 and 7.1 ask for (docs/scene-format.md,
    # "Barriers"): a width-only barrier the marks cross, their width jumping there, and a
    # stopping barrier whose marks taper over 3 mm.
    bb = [0, 0, 100, 100]
    res = [50, 50]
    curve = [[round(40 + 12 * math.sin(math.pi * t / 20), 3), round(5 + 4.5 * t, 3)]
             for t in range(21)]

    def left(x, y):  # left of the curve at height y
        t = (y - 5) / 4.5
        return x < 40 + 12 * math.sin(math.pi * t / 20)
    write("barrier-width-only.json", (100, 100),
          [{"name": "width-split", "mask": [rect(0, 0, 100, 100)],
            "barriers": [{"curve": curve, "splits": ["width"]}], "resolution": res,
            "width": scalar_grid(bb, res, lambda x, y: 0.25 if left(x, y) else 0.9),
            "spacing": 2.0, "direction": 15}])
    write("barrier-taper.json", (100, 100),
          [{"name": "tapered", "mask": [rect(0, 0, 100, 100)],
            "barriers": [{"curve": curve, "taper": 3}], "resolution": res,
            "width": 0.8, "spacing": 2.0, "direction": 15}])


def messy():
    # Paper Section 8.3's augmentations (docs/engine.md, "Choppiness and soft masks"): a
    # choppiness field growing from 0 (continuous marks) at the top to 0.6 at the bottom, and a
    # disc whose tone fades over a 15 mm feather inside its edge.
    bb = [0, 0, 100, 100]
    res = [50, 50]
    write("choppiness.json", (100, 100),
          [{"name": "choppy", "mask": [rect(0, 0, 100, 100)], "resolution": res,
            "width": 0.45, "spacing": 2.0, "direction": 15,
            "choppiness": scalar_grid(bb, res, lambda x, y: 0.6 * y / 100)}])
    write("soft-mask.json", (100, 100),
          [{"name": "soft", "mask": [circle(50, 50, 45)], "resolution": res,
            "width": 0.45, "spacing": 1.5, "direction": 30,
            "ops": [{"op": "feather", "width": 15}]}])


def critical():
    # Critical points of the direction field (docs/engine.md, "Critical points and loops"): a
    # vortex about (30, 50) plus a source at (70, 50), both falling off as 1/r, so their sum
    # vanishes at a saddle, (50, 30).
    bb = [0, 0, 100, 100]
    res = [50, 50]

    def d(x, y):
        ax, ay, bx, by = x - 30, y - 50, x - 70, y - 50
        ra, rb = ax * ax + ay * ay, bx * bx + by * by
        return (-ay / ra + bx / rb, ax / ra + by / rb)
    write("critical-points.json", (100, 100),
          [{"name": "critical", "mask": [rect(0, 0, 100, 100)], "resolution": res,
            "width": 0.4, "spacing": 2.0, "direction": tensor_grid(bb, res, d)}])


if __name__ == "__main__":
    fig02()
    fig21()
    fig23()
    fig24()
    fig25()
    fig27()
    fig33()
    default()
    illustration_a3()
    occlusion()
    open_ends()
    messy()
    critical()
