#!/usr/bin/env bash
# The peer comparison against VTK (optional, not in CI; docs/bench.md "VTK peer comparison").
#   scripts/vtk_peer/run.sh [OUT_DIR]        (default build/vtk-peer)
# Creates a virtual environment (~/.cache/visorder-vtk-venv, or $VTK_VENV) with VTK 9.x and
# NumPy from PyPI, then for helix (100K cells), slabs 20x20x40 with 4 gaps and spx, each from two
# views: times VTK's vtkCellCenterDepthSort, writes its order in our order-file format, checks it
# with `visorder verify --order`, runs `visorder bench` for our sorters on the same mesh and view,
# and times VTK's unstructured-grid volume mappers offscreen (skipped when they cannot run
# headless). Report: OUT_DIR/report.md and report.json.
# Environment: VISORDER (the binary), PEER_SIZE (512x512), PEER_REPEATS (3),
# PEER_DIRS ("0,1,0.3;-0.3,-0.5,0.8"), PEER_MAPPERS (zsweep,raycast,projected_tetrahedra; empty: none).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
visorder="${VISORDER:-$root/build/apps/visorder/visorder}"
out="${1:-$root/build/vtk-peer}"
venv="${VTK_VENV:-$HOME/.cache/visorder-vtk-venv}"
[ -x "$visorder" ] || { echo "vtk_peer: no visorder at $visorder (build it or set VISORDER)" >&2; exit 2; }
if [ ! -x "$venv/bin/python" ]; then
  echo "vtk_peer: creating $venv" >&2
  python3 -m venv "$venv"
fi
if ! "$venv/bin/python" -c "import vtk, numpy" 2>/dev/null; then
  echo "vtk_peer: pip install vtk numpy (VTK 9.x from PyPI)" >&2
  "$venv/bin/python" -m pip install --quiet "vtk>=9,<10" numpy
fi
mkdir -p "$out"
exec "$venv/bin/python" "$here/peer_run.py" "$visorder" "$(cd "$out" && pwd)"
