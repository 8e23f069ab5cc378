#!/usr/bin/env bash
# Makes the pictures of docs/layout.md with `burin preview` (run from the repo root after a
# build; BURIN=path/to/burin to use another binary).
set -euo pipefail
BURIN=${BURIN:-build/cli/burin}
d=configs/scenes/default.json
l=configs/scenes/layout-landscape.json
p() { "$BURIN" preview "$@" -q; }
p $d -o docs/img/layout-as-drawn.png --px-per-mm 2
p $d -o docs/img/layout-center.png --center --px-per-mm 2
p $d -o docs/img/layout-center-ink.png --center ink --px-per-mm 2
p $d -o docs/img/layout-fit.png --fit --margin 15 --px-per-mm 2
p $d -o docs/img/layout-scale-offset.png --scale 0.5 --offset 20,30 --px-per-mm 2
p $d -o docs/img/layout-rotate.png --paper A4-landscape --rotate 90 --center --px-per-mm 2
p $d -o docs/img/layout-margin.png --margin 40,10,10,40 --center --px-per-mm 2
p $l -o docs/img/layout-auto.png --paper A4 --px-per-mm 2
p $l -o docs/img/layout-letter-fit.png --paper Letter --orientation landscape --fit --margin 10 \
  --px-per-mm 2
p $l -o docs/img/layout-roland-center.png --machine roland-dxy1300 --center --px-per-mm 1
