#!/usr/bin/env bash
# Installs burin's Inkscape extension (inkscape/*.inx + *.py: Extensions > burin > Hatch, Plot,
# Shape parameters) into the user's Inkscape extensions folder, replacing an older copy.
# Usage: scripts/install-inkscape-extension.sh [--link] [FOLDER]
#   --link  symlink the files instead of copying them (edits in the repository take effect)
#   FOLDER  default: the folder `inkscape --user-data-directory` names, plus /extensions/burin
set -euo pipefail
src="$(cd "$(dirname "$0")/../inkscape" && pwd)"
link=0
if [ "${1:-}" = "--link" ]; then link=1; shift; fi
if [ $# -ge 1 ]; then
  dest=$1
else
  command -v inkscape >/dev/null || {
    echo "install-inkscape-extension: inkscape not found on PATH; give the folder" >&2; exit 1; }
  dest="$(inkscape --user-data-directory 2>/dev/null)/extensions/burin"
fi
mkdir -p "$dest"
rm -f "$dest"/burin_*.inx "$dest"/burin_*.py
for f in "$src"/burin_*.inx "$src"/burin_*.py; do
  if [ "$link" = 1 ]; then ln -s "$f" "$dest/"; else install -m 0644 "$f" "$dest/"; fi
done
echo "installed the burin extension in $dest; restart Inkscape, then Extensions > burin"
command -v burin >/dev/null ||
  echo "note: burin is not on PATH: put it there, or give its path in each dialog's field" >&2
