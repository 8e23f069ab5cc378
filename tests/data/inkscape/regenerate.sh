#!/usr/bin/env bash
# Rewrites the test drawings in this folder with the real Inkscape (1.2.2, Debian 12), from the
# hand-made starting points in sources/: Inkscape opens each one, converts its basic shapes to
# paths as it does for Path > Object to Path, and saves it as Inkscape SVG. The tests read the
# files Inkscape wrote, never the sources. Usage: tests/data/inkscape/regenerate.sh
set -euo pipefail
cd "$(dirname "$0")"
inkscape_save() {  # SOURCE OUT [ACTIONS]: Inkscape applies ACTIONS, then saves as Inkscape SVG
  local actions=${3:+$3;}
  inkscape --actions="${actions}export-filename:$2;export-do" "$1" \
    2>/dev/null
  # The session's own name of the file, not the source's.
  sed -i "s|sodipodi:docname=\"[^\"]*\"|sodipodi:docname=\"$(basename "$2")\"|" "$2"
}
inkscape_save sources/torso.svg torso.svg "select-by-id:mask-outer,ellipse900;object-to-path"
inkscape_save sources/letter-px.svg letter-px.svg "select-by-id:mask1;object-to-path"
inkscape_save sources/bad-unmarked.svg bad-unmarked.svg
inkscape_save sources/ellipse-a3.svg ellipse-a3.svg \
  "select-by-id:mask-wide,mask-shifted,mask-tall,mask-offset,mask-narrow;object-to-path"
