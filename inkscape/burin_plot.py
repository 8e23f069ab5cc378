#!/usr/bin/env python3
"""Extensions > burin > Plot: the fields of `burin plot` as a dialog. burin's progress lines and
errors go to Inkscape's extension message window; a dry run reports the plan and time estimate
without sending anything. The document is not changed (the marks layer is ignored by burin)."""
import inkex

import burin_common as bc

# Layout options of `burin plot` and the value that means "not given": only options that differ
# are passed, so the dialog also works with a burin that predates some of them.
LAYOUT_DEFAULTS = {
    "orientation": "auto",
    "rotate": "0",
    "center": "none",  # "none" = not centred; canvas or ink otherwise
    "fit": False,
    "scale": 1.0,
    "offset": "",
    "margin": "",
}


def plot_arguments(o, document_path):
    """burin plot's command line for the dialog's options (without the executable)."""
    args = ["plot", document_path, "--machine", o.machine.strip() or "generic-grbl-servo"]
    # keep_output: inkex itself owns --output (where the effect's document goes).
    for name, option in (("port", "--port"), ("paper", "--paper"), ("preview", "--preview"),
                         ("keep_output", "--output")):
        value = getattr(o, name).strip()
        if value:
            args += [option, value]
    if o.passes.strip() not in ("", "auto"):
        args += ["--passes", o.passes.strip()]
    for name, default in LAYOUT_DEFAULTS.items():
        value = getattr(o, name)
        if isinstance(value, str):
            value = value.strip()
        if name == "scale" and abs(value - default) < 1e-12 or value == default:
            continue
        if name == "fit":
            args.append("--fit")
        elif name == "center" and value == "ink":
            args += ["--center", "ink"]
        elif name == "center":
            args.append("--center")  # canvas: the option's own default
        else:
            args += [f"--{name}", f"{value:g}" if isinstance(value, float) else value]
    if o.dry_run:
        args.append("--dry-run")
    return args


class Plot(inkex.EffectExtension):
    def add_arguments(self, pars):
        pars.add_argument("--tab", default="device")
        pars.add_argument("--burin", default="")
        pars.add_argument("--machine", default="generic-grbl-servo")
        pars.add_argument("--port", default="")
        pars.add_argument("--paper", default="")
        pars.add_argument("--passes", default="auto")
        pars.add_argument("--preview", default="")
        pars.add_argument("--keep_output", default="")
        pars.add_argument("--dry_run", type=inkex.Boolean, default=False)
        pars.add_argument("--orientation", default="auto",
                          choices=["auto", "portrait", "landscape"])
        pars.add_argument("--rotate", default="0", choices=["0", "90", "180", "270"])
        pars.add_argument("--center", default="none", choices=["none", "canvas", "ink"])
        pars.add_argument("--fit", type=inkex.Boolean, default=False)
        pars.add_argument("--scale", type=float, default=1.0)
        pars.add_argument("--offset", default="")
        pars.add_argument("--margin", default="")

    def effect(self):
        exe = bc.find_burin(self.options.burin)
        name = bc.document_name(self)
        with bc.TempDocument(self.document, name=name) as temp:
            bc.run_burin(exe, plot_arguments(self.options, temp.path), temp, name, stream=True)
        return False  # nothing in the document changed

    def save(self, stream):
        pass  # a plot leaves the document as it is: nothing to hand back to Inkscape


if __name__ == "__main__":
    Plot().run()
