#!/usr/bin/env python3
"""Extensions > burin > Hatch: runs `burin hatch` on the document and shows the marks in a
locked layer "burin marks", one sub-group per hatched layer. A second run replaces the marks of
the layers it hatches. Each mark is its outline at the mark's width (tapers included), filled
with its pen's colour, exactly as `burin hatch -o marks.svg` draws it."""
from lxml import etree

import inkex

import burin_common as bc

SVG_NS = "http://www.w3.org/2000/svg"


def marks_layer(svg):
    """The existing marks layer, or a new one on top of every other layer."""
    for el in svg:
        if bc.is_layer_like(el) and bc.is_marks_layer(el):
            return el
    layer = inkex.Layer.new(bc.MARKS_LABEL)
    layer.set("id", svg.get_unique_id("burin-marks"))
    layer.set("data-burin-role", bc.MARKS_ROLE)
    svg.append(layer)
    return layer


def read_marks(path):
    """(fill colour, path data) of each mark in burin's marks SVG (scene mm)."""
    root = etree.parse(path).getroot()
    group = root.find(f"{{{SVG_NS}}}g[@id='marks']")
    if group is None:
        raise inkex.AbortExtension(f"{path}: no marks group in burin's output")
    return [(p.get("fill", "#000000"), p.get("d")) for p in group.iter(f"{{{SVG_NS}}}path")]


class Hatch(inkex.EffectExtension):
    def add_arguments(self, pars):
        pars.add_argument("--tab", default="options")
        pars.add_argument("--scope", default="all", choices=["all", "selected"])
        pars.add_argument("--seeding", default="neighbour", choices=["neighbour", "grid", "line"])
        pars.add_argument("--burin", default="")

    def effect(self):
        exe = bc.find_burin(self.options.burin)
        layers = bc.shape_layers(self.svg)
        if self.options.scope == "selected":
            wanted = bc.target_layers(self)
            layers = [l for l in layers if l in wanted]
        if not layers:
            raise inkex.AbortExtension(
                "nothing to hatch: no visible hatching-shape layer (docs/inkscape.md)")
        marks = marks_layer(self.svg)
        marks.set(inkex.addNS("insensitive", "sodipodi"), "true")  # locked
        # The marks are in scene mm; one transform maps them to the document's user units.
        k = self.svg.unittouu("1mm")
        vb = self.svg.get_viewbox()
        marks.set("transform", f"matrix({k:.9g},0,0,{k:.9g},{vb[0]:.9g},{vb[1]:.9g})")
        if self.options.scope == "all":  # marks of deleted or hidden layers go too
            for old in list(marks):
                marks.remove(old)
        total = 0
        for layer in layers:
            total += self.hatch_layer(exe, layer, marks)
        inkex.errormsg(f"burin: {total} marks in {len(layers)} layer(s)")

    def hatch_layer(self, exe, layer, marks):
        source = layer.get("id")
        name = bc.document_name(self)
        with bc.TempDocument(self.document, keep_ids={source}, name=name) as temp:
            out = temp.file("marks.svg")
            bc.run_burin(exe, ["hatch", temp.path, "-o", out, "-q",
                               "--seeding", self.options.seeding], temp, name)
            found = read_marks(out)
        for old in marks.findall(f"{{{SVG_NS}}}g[@data-burin-source='{source}']"):
            marks.remove(old)
        group = etree.SubElement(marks, f"{{{SVG_NS}}}g")
        group.set("id", self.svg.get_unique_id(f"burin-marks-{source}"))
        group.set("data-burin-source", source)
        group.set(inkex.addNS("label", "inkscape"),
                  "marks of " + (layer.get(inkex.addNS("label", "inkscape")) or source))
        for colour, d in found:
            p = etree.SubElement(group, f"{{{SVG_NS}}}path")
            p.set("style", f"fill:{colour};stroke:none")
            p.set("d", d)
        return len(found)


if __name__ == "__main__":
    Hatch().run()
