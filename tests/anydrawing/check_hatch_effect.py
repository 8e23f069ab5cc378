#!/usr/bin/python3
"""The Inkscape extension's Hatch shows the marks `burin plot` draws, on the auto-mode drawings
(docs/any-drawing.md, "Measured"): Extensions > burin > Hatch is run as Inkscape runs it (python3
inkscape/burin_hatch.py DOCUMENT, the document back on stdout), and the marks it writes into the
document's "burin marks" layer are compared with what `burin plot` draws of the same document:
  the same count: as many marks in the layer as plot plans (burin plot --dry-run)
  the same points: every pen-down vertex of plot's G-code (generic-grbl-servo, placed as drawn)
      is a point of a mark the extension shows (or on a pass of one wider than the nib), and
      both ends of every one-pass mark it shows are plotted
A mark in the layer is its outline (one side forward, the other back, as burin hatch writes it):
its spine point i is the middle of outline points i and n-1-i, its width their distance.
Usage: check_hatch_effect.py BURIN_EXE [DRAWING.svg ...]; exit 0 when every drawing passes.
Needs /usr/bin/python3 with lxml, numpy, scipy, and Inkscape (for inkex, its extensions folder).
"""
import os
import re
import subprocess
import sys
import tempfile

from lxml import etree

from check_any_drawing import DATA, pen_down_vertices, run, same_points

HERE = os.path.dirname(os.path.abspath(__file__))
EXTENSION = os.path.join(HERE, "..", "..", "inkscape")
NS = {"svg": "http://www.w3.org/2000/svg"}


def effect_env():
    """The environment Inkscape gives an effect: its own extensions folder (inkex) and ours."""
    data = subprocess.run(["inkscape", "--system-data-directory"], capture_output=True,
                          text=True, timeout=120).stdout.strip()
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [os.path.join(data, "extensions"), EXTENSION] +
        ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    return env


def hatch_effect(burin, svg, env):
    """The document as the Hatch effect returns it to Inkscape; its stderr must be empty
    (Inkscape shows any stderr of a successful effect in a warning box)."""
    r = subprocess.run([sys.executable, os.path.join(EXTENSION, "burin_hatch.py"),
                        "--burin=" + burin, svg], capture_output=True, timeout=600, env=env,
                       stdin=subprocess.DEVNULL)
    if r.returncode != 0:
        sys.exit("the Hatch effect failed on %s:\n%s" % (svg, r.stderr.decode()))
    # A filled letter of 0.3 mm lines is megabytes of path data on one line.
    return etree.fromstring(r.stdout, etree.XMLParser(huge_tree=True)), r.stderr.decode()


def shown_marks(root):
    """The marks of the effect's layer as burin hatch's JSON marks: {"points": [[x, y, w]]}."""
    layer = root.find("svg:g[@data-burin-role='marks']", NS)
    if layer is None:
        return None
    marks = []
    for path in layer.iter("{%s}path" % NS["svg"]):
        outline = [tuple(map(float, t.split(",")))
                   for t in path.get("d").replace("M", " ").replace("Z", " ").split()]
        n = len(outline)
        points = []
        for i in range(n // 2):
            (lx, ly), (rx, ry) = outline[i], outline[n - 1 - i]
            # The outline's 4 decimals: the width to 3 (a nib-wide mark stays nib-wide).
            width = round(((lx - rx) ** 2 + (ly - ry) ** 2) ** .5, 3)
            points.append([(lx + rx) / 2, (ly + ry) / 2, width])
        marks.append({"points": points})
    return marks


def check(burin, svg, env):
    name = os.path.basename(svg)
    with tempfile.TemporaryDirectory() as tmp:
        root, stderr = hatch_effect(burin, svg, env)
        marks = shown_marks(root)
        gcode = os.path.join(tmp, "plot.gcode")
        run([burin, "plot", svg, "--preview", os.path.join(tmp, "plot.png"), "-o", gcode, "-q"])
        dry = run([burin, "plot", svg, "--dry-run"])
        m = re.search(r"planned (\d+) marks", dry.stdout + dry.stderr)
        planned = int(m.group(1)) if m else -1
        plotted = pen_down_vertices(gcode)
    if marks is None:
        return ["%s: the Hatch effect wrote no marks layer" % name]
    explained, ends = same_points(marks, plotted)
    print("%-18s Hatch effect: %d marks shown, plot plans %d; plotted vertices on shown marks "
          "%.2f %%, one-pass mark ends plotted %.2f %%" %
          (name, len(marks), planned, 100 * explained, 100 * ends))
    failures = []
    if len(marks) != planned:
        failures.append("%s: Hatch shows %d marks, plot plans %d" % (name, len(marks), planned))
    if explained < 1 or ends < 1:
        failures.append("%s: plot's points are not the shown marks' (%.2f %% of its vertices, "
                        "%.2f %% of the mark ends)" % (name, 100 * explained, 100 * ends))
    if stderr:
        failures.append("%s: the Hatch effect wrote to stderr on success: %s" % (name, stderr))
    return failures


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    burin = os.path.abspath(sys.argv[1])
    drawings = sys.argv[2:] or sorted(
        os.path.join(DATA, f) for f in os.listdir(DATA) if f.endswith(".svg"))
    env = effect_env()
    failures = []
    for svg in drawings:
        failures += check(burin, svg, env)
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
