#!/usr/bin/env bash
# The README's CAD picture: a DXF drawing goes to a rendered semantic map.
# Usage: docs/cad-example/run.sh [BUILD_DIR]   (from the repository root; default build/)
# Needs a floorcue built with CAD support (libgdal-dev), python3-ezdxf, and for the picture of
# the drawing python3-matplotlib (skipped when absent).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
floorcue="${1:-build}/cli/floorcue"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python=/usr/bin/python3
# The test drawing of tests/core/cad: a 10 m x 6 m office in millimetres, with walls as lines,
# wide polylines, an arc and a hatch, door blocks, room labels as TEXT and MTEXT, fixture
# blocks, a dimension and a title block (tests/data/cad/make_drawings.py describes it).
"$python" tests/data/cad/make_drawings.py "$work" >/dev/null
"$floorcue" cad layers "$work/office_mm.dxf"
"$floorcue" cad import "$work/office_mm.dxf" --blocks docs/cad-example/fixtures.json \
  -o "$work/office.floorcue.json" --preview docs/cad-map.png
if "$python" -c "import matplotlib" 2>/dev/null; then
  # The floor hatch and the title block (far to the right) are left out of this picture only.
  "$python" docs/cad-example/draw_dxf.py "$work/office_mm.dxf" docs/cad-drawing.png A-FLOR-PATT A-ANNO-TTLB \
    2> >(grep -v findfont >&2)
fi
echo "wrote docs/cad-map.png and docs/cad-drawing.png"
