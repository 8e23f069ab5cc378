#!/usr/bin/env python3
"""Extensions > burin > Shape parameters: writes a layer's data-burin-* attributes (spacing,
width, angle, pen) from a dialog, on the layers of the selection or the current layer. A value
also written as a word in the layer's label ("torso spacing=2") is taken out of the label, so
the two never disagree (burin refuses a parameter given twice with different values)."""
import re

import inkex

import burin_common as bc

# (dialog option, attribute / label key, unit written): the table of docs/inkscape.md.
PARAMETERS = [
    ("spacing", "spacing", "mm"),
    ("width", "width", "mm"),
    ("angle", "angle", "degrees"),
    ("pen", "pen", ""),
]


def set_parameter(layer, key, value):
    layer.set(f"data-burin-{key}", value)
    label_key = inkex.addNS("label", "inkscape")
    label = layer.get(label_key)
    if label is not None:
        cleaned = re.sub(rf"(^|\s){re.escape(key)}=\S*", "", label).strip()
        if cleaned != label.strip():
            layer.set(label_key, re.sub(r"\s+", " ", cleaned))


def format_number(v):
    return f"{v:.6g}"


class ShapeParameters(inkex.EffectExtension):
    def add_arguments(self, pars):
        pars.add_argument("--tab", default="parameters")
        for name, _, _ in PARAMETERS:
            pars.add_argument(f"--set_{name}", type=inkex.Boolean, default=False)
        pars.add_argument("--spacing", type=float, default=2.0)
        pars.add_argument("--width", type=float, default=0.35)
        pars.add_argument("--angle", type=float, default=45.0)
        pars.add_argument("--pen", type=int, default=1)

    def effect(self):
        chosen = [(name, key) for name, key, _ in PARAMETERS
                  if getattr(self.options, f"set_{name}")]
        if not chosen:
            raise inkex.AbortExtension("no parameter ticked: tick the ones to write")
        layers = bc.target_layers(self)
        for layer in layers:
            if bc.is_marks_layer(layer):
                raise inkex.AbortExtension(
                    '"burin marks" holds burin\'s output, not a hatching shape: select a '
                    "drawing layer")
            for name, key in chosen:
                value = getattr(self.options, name)
                set_parameter(layer, key, str(value) if isinstance(value, int)
                              else format_number(value))


if __name__ == "__main__":
    ShapeParameters().run()
