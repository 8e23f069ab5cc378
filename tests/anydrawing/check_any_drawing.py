#!/usr/bin/python3
"""End-to-end check of auto mode (docs/any-drawing.md) on Inkscape-written drawings.

For each drawing in tests/data/anydrawing: the real Inkscape renders the page and every object
alone to PNG (one Inkscape run: the reference paint), `burin plot` draws it on the built-in
simulator (its preview raster is what the pen put on paper), and `burin hatch` must give the
marks Plot draws. Measured, with the thresholds of docs/any-drawing.md:
  ink outside the painted area (grown by half a nib + 1 px)  <= 0.5 % of all ink
  ink inside holes (unpainted areas enclosed by paint, shrunk by half a nib + 1 px) = 0 mm
  every stroke: its visible rendered pixels within half a nib (+1 px) of plotted ink >= 99 %
  every filled object: tone of the plot (raster blurred by sigma = max(1 mm, 1.5 x spacing),
      mean inside the visible object eroded by 2 sigma) within 0.05 of its rendered darkness
  hatch marks == plot marks: the same count (burin plot --dry-run's planned marks) and the same
      points (every pen-down vertex of plot's G-code is a hatch mark point or on a pass of a
      wide mark; both ends of every one-pass mark inked all along are plotted)
Prints one table row per object. Exit 0 when every figure is inside its threshold.
Usage: check_any_drawing.py BURIN_EXE [DRAWING.svg ...]
Needs /usr/bin/python3 with numpy, PIL and scipy (scripts/install-deps.sh) and inkscape.
"""
import json
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import numpy as np
from lxml import etree
from PIL import Image
from scipy import ndimage
from scipy.spatial import cKDTree

PX_PER_MM = 10  # the simulator's preview raster
NIB = 0.3  # mm, pen 1 of generic-grbl-servo (all test drawings are black and grey)
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data", "anydrawing")
SVG = "{http://www.w3.org/2000/svg}"

MAX_OUTSIDE = 0.005  # share of all ink
MAX_TONE_ERROR = 0.05
MIN_STROKE_COVERED = 0.99


def darkness(path):
    """1 - Rec. 709 luma of the sRGB values over white paper, 0..1."""
    img = Image.open(path)
    rgba = np.asarray(img.convert("RGBA"), dtype=np.float64) / 255
    lum = 0.2126 * rgba[..., 0] + 0.7152 * rgba[..., 1] + 0.0722 * rgba[..., 2]
    a = rgba[..., 3]
    return np.clip(1 - (a * lum + (1 - a)), 0, 1)


def grown(mask, r_px):
    return ndimage.distance_transform_edt(~mask) <= r_px


def shrunk(mask, r_px):
    return ndimage.distance_transform_edt(mask) > r_px


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        sys.exit("failed: %s\n%s%s" % (" ".join(cmd), r.stdout, r.stderr))
    return r


def objects(svg):
    """(id, kind) of every drawn element in document order: kind "stroke" for fill:none,
    "fill+stroke" for a fill with a visible stroke (its own or inherited from a group), else
    "fill"; what sits in <defs> or a <clipPath> is not drawn by itself."""
    out = []

    def props(el, inherited):
        got = dict(inherited)
        for key in ("fill", "stroke", "stroke-width"):
            if el.get(key) is not None:
                got[key] = el.get(key)
        for decl in (el.get("style") or "").split(";"):
            key, _, value = decl.partition(":")
            if key.strip() in ("fill", "stroke", "stroke-width"):
                got[key.strip()] = value.strip()
        return got

    def stroked(p):
        width = re.match(r"\s*([\d.eE+-]+)", p.get("stroke-width", "1"))
        return p.get("stroke", "none") != "none" and (width is None or float(width.group(1)) > 0)

    def walk(el, inherited):
        tag = el.tag.replace(SVG, "")
        if tag in ("defs", "clipPath"):
            return
        p = props(el, inherited)
        if tag in ("rect", "path", "circle", "ellipse", "use") and el.get("id"):
            kind = "stroke" if p.get("fill") == "none" else "fill+stroke" if stroked(p) else "fill"
            out.append((el.get("id"), kind))
        for child in el:
            walk(child, p)

    walk(ET.parse(svg).getroot(), {})
    return out


def export_each(svg, ids, tmp, prefix, page=None):
    """{id: darkness} of each object alone (export-id-only) in one Inkscape run, and the page's
    darkness first when `page` names its PNG."""
    actions = ["export-filename:" + page, "export-do"] if page else []
    files = {}
    for i, oid in enumerate(ids):
        files[oid] = os.path.join(tmp, "%s%d.png" % (prefix, i))
        actions += ["export-id:" + oid, "export-id-only", "export-filename:" + files[oid],
                    "export-do"]
    run(["inkscape", "--export-type=png", "--export-dpi=%g" % (PX_PER_MM * 25.4),
         "--export-background=white", "--export-background-opacity=1", "--export-area-page",
         "--actions=" + ";".join(actions), svg])
    return {oid: darkness(f) for oid, f in files.items()}


def inkscape_renders(svg, ids, stroke_ids, tmp):
    """The page and each object alone, rendered in one Inkscape run, and the strokes alone of
    the filled and stroked objects `stroke_ids` (a second run, on a copy where their fill is
    none: Inkscape opens one document per run).
    Inkscape 1.2.2 paints objects with visibility:hidden (SVG 1.1 11.5 hides them, and so does
    burin): the reference is rendered from a copy where they are display:none."""
    with open(svg) as f:
        text = f.read()
    text = re.sub(r"visibility\s*:\s*hidden", "display:none", text)
    text = re.sub(r'visibility="hidden"', 'display="none"', text)
    svg = os.path.join(tmp, "reference.svg")
    with open(svg, "w") as f:
        f.write(text)
    page = os.path.join(tmp, "page.png")
    rendered = export_each(svg, ids, tmp, "obj", page)
    strokes = {}
    if stroke_ids:
        strokes = export_each(unfilled(svg, stroke_ids, tmp), stroke_ids, tmp, "stroke")
    return darkness(page), rendered, strokes


def unfilled(svg, ids, tmp):
    """A copy of svg where the elements `ids` have fill:none (their strokes alone)."""
    tree = etree.parse(svg)
    for oid in ids:
        el = tree.getroot().find(".//*[@id='%s']" % oid)
        el.set("fill", "none")
        style = re.sub(r"(^|;)\s*fill\s*:[^;]*", r"\1", el.get("style") or "")
        el.set("style", (style + ";fill:none").lstrip(";"))
    out = os.path.join(tmp, "unfilled-%d.svg" % len(os.listdir(tmp)))
    tree.write(out)
    return out


def hatch_stats(burin, svg, tmp):
    """(largest spacing per shape name, marks) from burin hatch --stats and its marks file."""
    marks = os.path.join(tmp, "marks.json")
    r = run([burin, "hatch", svg, "-o", marks, "-q", "--stats"])
    spacing = {}
    for line in r.stdout.splitlines():
        if line.startswith("shape "):  # shape "NAME" pen P spacing A..B mm
            name = line[line.index('"') + 1:line.rindex('"')]
            spacing[name] = max(spacing.get(name, 0), float(line.split("..")[1].split()[0]))
    with open(marks) as f:
        return spacing, json.load(f)["marks"]


def plot_raster(burin, svg, tmp):
    """What burin plot drew on the simulator, the number of marks it planned and the pen-down
    vertices of its G-code (generic-grbl-servo, placed as drawn: machine mm = page mm)."""
    png, gcode = os.path.join(tmp, "plot.png"), os.path.join(tmp, "plot.gcode")
    run([burin, "plot", svg, "--preview", png, "-o", gcode, "-q"])
    dry = run([burin, "plot", svg, "--dry-run"])
    m = re.search(r"planned (\d+) marks", dry.stdout + dry.stderr)
    return darkness(png), int(m.group(1)) if m else -1, pen_down_vertices(gcode)


def pen_down_vertices(gcode):
    """Every point the pen is down at (M3 down, M5 up; G1 X.. Y.., modal axes)."""
    out, down, pos = [], False, (0.0, 0.0)
    with open(gcode) as f:
        for line in f:
            line = line.split(";")[0].strip()
            if line.startswith("M3"):
                down = True
                out.append(pos)
            elif line.startswith("M5"):
                down = False
            else:
                axes = dict(re.findall(r"([XY])(-?[\d.]+)", line))
                if axes:
                    pos = (float(axes.get("X", pos[0])), float(axes.get("Y", pos[1])))
                    if down:
                        out.append(pos)
    return np.array(out).reshape(-1, 2)


def segment_distance(q, line):
    """Distance of each point of q to the polyline `line`."""
    if len(line) == 1:
        return np.hypot(*(q - line[0]).T)
    a, b = line[:-1], line[1:]
    ab = b - a
    t = np.clip(((q[:, None, :] - a) * ab).sum(2) / np.maximum((ab * ab).sum(1), 1e-300), 0, 1)
    nearest = a + t[..., None] * ab
    return np.hypot(*(q[:, None, :] - nearest).transpose(2, 0, 1)).min(1)


def same_points(marks, plotted):
    """Plot draws Hatch's marks: every plotted vertex is a point of a hatch mark (the planner
    only drops points when it simplifies) or on a pass of a mark wider than the nib (within
    half its width of its points), and both ends of every one-pass mark inked all along are plotted.
    Returns (share of plotted vertices explained, share of one-pass ends plotted)."""
    tol = 0.0015  # the G-code's 3 decimals
    points = np.array([p[:2] for m in marks for p in m["points"]]).reshape(-1, 2)
    if len(plotted) == 0 or len(points) == 0:
        return float(len(plotted) == len(points)), float(len(plotted) == len(points))
    d, _ = cKDTree(points).query(plotted)
    unexplained = plotted[d > tol]
    wide = [m for m in marks if max(p[2] for p in m["points"]) > NIB + 1e-9]
    if len(unexplained) and wide:
        ok = np.zeros(len(unexplained), dtype=bool)
        for m in wide:
            pts = np.array([p[:2] for p in m["points"]])
            # Half the width, by sqrt 2 where a right-angled join mitres the outer pass.
            half = max(p[2] for p in m["points"]) / 2 * np.sqrt(2) + tol
            ok |= segment_distance(unexplained, pts) <= half
        unexplained = unexplained[~ok]
    # Marks whose width reaches 0 somewhere are cut there by the planner (between points):
    # their ends are not compared, only their plotted vertices above.
    ends = np.array([m["points"][i][:2] for m in marks for i in (0, -1)
                     if max(p[2] for p in m["points"]) <= NIB + 1e-9
                     and min(p[2] for p in m["points"]) > 0]).reshape(-1, 2)
    de = cKDTree(plotted).query(ends)[0] if len(ends) else np.zeros(0)
    return 1 - len(unexplained) / len(plotted), (de <= tol).mean() if len(ends) else 1.0


def check(burin, svg):
    name = os.path.basename(svg)
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        objs = objects(svg)
        ref, rendered, strokes = inkscape_renders(
            svg, [oid for oid, _ in objs], [oid for oid, k in objs if k == "fill+stroke"], tmp)
        h, w = ref.shape
        sim, planned, plotted = plot_raster(burin, svg, tmp)
        sim = sim[:h, :w]
        spacing, marks = hatch_stats(burin, svg, tmp)
        hatched = len(marks)
        explained, ends = same_points(marks, plotted)
        paint = ref > 0.02
        ink = sim > 0.25
        total = ink.sum()
        reach_px = NIB / 2 * PX_PER_MM + 1
        outside = ink & ~grown(paint, reach_px)
        share = outside.sum() / max(total, 1)
        holes = shrunk(ndimage.binary_fill_holes(paint) & ~paint, reach_px)
        in_holes_mm = (ink & holes).sum() / PX_PER_MM ** 2 / NIB
        print("%-14s ink outside paint %.3f %%  ink in holes %.2f mm  marks: hatch %d, plot %d, "
              "plotted vertices on hatch's marks %.2f %%, one-pass mark ends plotted %.2f %%" %
              (name, 100 * share, in_holes_mm, hatched, planned, 100 * explained, 100 * ends))
        if share > MAX_OUTSIDE:
            failures.append("%s: %.3f %% of the ink outside the paint" % (name, 100 * share))
        if in_holes_mm > 0:
            failures.append("%s: %.2f mm of ink inside holes" % (name, in_holes_mm))
        if hatched != planned:
            failures.append("%s: hatch gives %d marks, plot plans %d" % (name, hatched, planned))
        if explained < 1 or ends < 1:
            failures.append("%s: plot's points are not hatch's (%.2f %% of its vertices, %.2f %% of "
                            "the mark ends)" % (name, 100 * explained, 100 * ends))
        reach = grown(ink, reach_px)
        # The plotted lines alone: the plot of a copy with every fill left out, so that no
        # hatching near a stroke (its own fill's included) counts as covering it.
        filled = [oid for oid, kind in objs if kind != "stroke"]
        lines_reach = None
        if any(kind == "fill+stroke" for _, kind in objs):
            lines_png = os.path.join(tmp, "lines.png")
            run([burin, "plot", unfilled(os.path.join(tmp, "reference.svg"), filled, tmp),
                 "--preview", lines_png, "-o", os.path.join(tmp, "lines.gcode"), "-q"])
            lines_reach = grown(darkness(lines_png)[:h, :w] > 0.25, reach_px)
        blurred = {}
        # What objects painted later cover: a stroke is measured where it shows on the page.
        later = np.zeros_like(paint)
        covered_by_later = {}
        for oid, _ in reversed(objs):
            covered_by_later[oid] = later.copy()
            later |= (rendered[oid] > 0.02) & paint
        for oid, kind in objs:
            obj = rendered[oid]
            # What of the object is visible on the page: painted in its own render and in the
            # page's (an object hidden by visibility, or covered by one painted later, is not).
            region = (obj > 0.02) & paint
            if not region.any():
                print("  %-18s (draws nothing: hidden, white or covered)" % oid)
                continue
            if kind in ("stroke", "fill+stroke"):
                # Every pixel of the stroke as Inkscape paints it (alone: its fill left out),
                # where it shows on the page, within half a nib (+1 px) of plotted ink.
                line = obj if kind == "stroke" else strokes[oid]
                mask = (line > 0.5) & (ref > 0.5) & ~covered_by_later[oid]
                covered = (mask & reach).sum() / max(mask.sum(), 1)
                alone = covered if kind == "stroke" else (
                    (mask & lines_reach).sum() / max(mask.sum(), 1))
                print("  %-18s stroke covered %.2f %% of %.0f mm^2 (by its lines alone %.2f %%)" %
                      (oid, 100 * covered, mask.sum() / PX_PER_MM ** 2, 100 * alone))
                if min(covered, alone) < MIN_STROKE_COVERED:
                    failures.append("%s %s: stroke %.2f %% covered (%.2f %% by lines alone)" %
                                    (name, oid, 100 * covered, 100 * alone))
                if kind == "stroke":
                    continue
            s = spacing.get(oid, 0)
            sigma = max(1.0, 1.5 * s) * PX_PER_MM
            core = shrunk(region, 2 * sigma)
            if core.sum() < 100:
                print("  %-18s (too small for the tone measure at sigma %.1f mm)" %
                      (oid, sigma / PX_PER_MM))
                continue
            if sigma not in blurred:
                blurred[sigma] = [ndimage.gaussian_filter(a, sigma, mode="constant", truncate=3)
                                  for a in (sim, ref)]
            bs, br = blurred[sigma]
            plotted, target = bs[core].mean(), br[core].mean()
            print("  %-18s spacing %5.2f mm  sigma %4.1f mm  fill darkness %.3f  plot %.3f  "
                  "error %+.3f" % (oid, s, sigma / PX_PER_MM, target, plotted, plotted - target))
            if abs(plotted - target) > MAX_TONE_ERROR:
                failures.append("%s %s: tone %.3f vs %.3f" % (name, oid, plotted, target))
    return failures


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    burin = sys.argv[1]
    drawings = sys.argv[2:] or sorted(
        os.path.join(DATA, f) for f in os.listdir(DATA) if f.endswith(".svg"))
    failures = []
    for svg in drawings:
        failures += check(burin, svg)
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
