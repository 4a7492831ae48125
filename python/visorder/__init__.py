"""visorder: exact verification of visibility orders for unstructured meshes.

    import visorder
    mesh = visorder.read("helix.vtk")                  # or visorder.Mesh(...), visorder.from_vtk(grid)
    view = visorder.View.auto(mesh, (0, 1, 0.3), (512, 512))
    result = visorder.sort(mesh, view)                 # SXMPVO: result.order, .stats, .cycles
    check = visorder.verify(mesh, view, my_order)      # my renderer's order, in cell ids
    assert check.passed, check.summary()

Orders are numpy arrays of the mesh's own cell ids, back to front (the first composited first).
Images are float32 (height, width, 4) premultiplied RGBA, row 0 at the top. The work runs in
C++ with the GIL released. Invalid input raises InvalidInput (a ValueError) with the one-line
message the command line prints; a size limit raises ResourceLimit (a MemoryError).
"""
from __future__ import annotations

import json
import os
import warnings
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np

from ._results import (Cycle, CyclesReport, ImageError, Relation, SortResult, VerifyResult,
                       ViewCycles, Violation)
from ._visorder import InvalidInput, Mesh, ResourceLimit, View, has_oracle, read, sorter_names
from . import _visorder
from ._vtk import from_vtk, to_pyvista, to_vtk

for _cls in (InvalidInput, ResourceLimit, Mesh, View):
    _cls.__module__ = "visorder"  # tracebacks and reprs say visorder.InvalidInput, ...

__version__ = "0.1.0"
__all__ = [
    "Mesh", "View", "read", "from_vtk", "to_vtk", "to_pyvista", "sort", "verify", "render",
    "oracle", "cycles", "sorter_names", "InvalidInput", "ResourceLimit", "SortResult",
    "VerifyResult", "CyclesReport", "ViewCycles", "Cycle", "Relation", "Violation", "ImageError",
]

#: An order: cell ids back to front (any integer array-like), a SortResult, or a sorter's name.
OrderLike = Union[str, SortResult, Sequence[int], np.ndarray]
#: A transfer function: a preset ("default", "grey", "helix"), a JSON file path, JSON text,
#: a dict {"points": [[s, r, g, b, tau], ...]}, or the list of points.
TransferFunctionLike = Union[str, dict, Sequence[Sequence[float]], "os.PathLike[str]"]


def _tf_text(tf: TransferFunctionLike) -> str:
    if isinstance(tf, dict):
        return json.dumps(tf)
    if isinstance(tf, os.PathLike):
        return os.fspath(tf)
    if isinstance(tf, str):
        return tf
    return json.dumps({"points": [list(map(float, p)) for p in tf]})


def _order_arg(order: OrderLike):
    return order.order if isinstance(order, SortResult) else order


def sort(mesh: Mesh, view: View, sorter: str = "sxmpvo", threads: int = 1, *,
         max_cycles: int = 16, float_only: bool = False) -> SortResult:
    """A back-to-front order of all cells for `view` (``visorder sort``).

    SXMPVO (default) is image-space correct for every acyclic view; a cyclic view still gets a
    complete order, and ``result.cycles`` gives witness cycles with exact evidence. Other
    sorters: sorter_names(). threads=0 uses every hardware thread. float_only drops the exact
    fallbacks (for stability studies: no guarantee)."""
    return SortResult._from(_visorder._sort(mesh, view, sorter, threads, max_cycles, float_only))


def verify(mesh: Mesh, view: View, order: OrderLike = "sxmpvo", *,
           tf: TransferFunctionLike = "default", integrator: str = "exact", threads: int = 1,
           images: bool = True, keep_images: bool = False,
           max_examples: int = 10, check: Optional[bool] = None) -> VerifyResult:
    """Checks an order against the exact ray-per-pixel oracle (``visorder verify``).

    `order`: your renderer's order as cell ids back to front (ids of skipped lower-dimensional
    cells, which VTK's sorts include, are ignored and counted), a SortResult, or a sorter's name.
    Returns the violating pixels (the first `max_examples` listed), the image error of the
    software renderer in that order against the oracle's image (images=False: order only;
    keep_images: both images in the result), overlaps and cycles; ``result.passed``.
    `check`: the exact overlap test of the whole mesh (``visorder info --check``), which finds
    overlaps no pixel ray passes through: None runs it on meshes of at most 200,000 cells (as
    the command line), True always, False never; its result is ``result.mesh_check``."""
    if not has_oracle:
        raise RuntimeError("visorder was built without Embree: verify() needs the oracle")
    return VerifyResult._from(_visorder._verify(mesh, view, _order_arg(order), _tf_text(tf),
                                                integrator, threads, images, keep_images,
                                                max_examples, check))


def render(mesh: Mesh, view: View, order: Optional[OrderLike] = None, *,
           tf: TransferFunctionLike = "default", mode: str = "ea", integrator: str = "exact",
           threads: int = 1) -> np.ndarray:
    """The software cell-projection renderer's image (``visorder render``): float32
    (height, width, 4) premultiplied RGBA, row 0 at the top.

    mode "ea" (emission-absorption) composites in `order` (default: SXMPVO's; warns when the
    view is cyclic); "xray" and "mip" need no order."""
    d = _visorder._render(mesh, view, None if order is None else _order_arg(order), _tf_text(tf),
                          mode, integrator, threads)
    if d["cyclic"]:
        warnings.warn("the view is cyclic: no order is image-space correct (see visorder.cycles)",
                      RuntimeWarning, stacklevel=2)
    return d["image"]


def oracle(mesh: Mesh, view: View, *, tf: TransferFunctionLike = "default",
           integrator: str = "exact", threads: int = 1) -> np.ndarray:
    """The oracle's exact reference image (``visorder oracle``): every cell along every pixel
    ray in exact depth order, composited with the renderer's integrator. float32
    (height, width, 4) premultiplied RGBA."""
    if not has_oracle:
        raise RuntimeError("visorder was built without Embree: oracle() needs Embree")
    return _visorder._oracle(mesh, view, _tf_text(tf), integrator, threads)["image"]


def cycles(mesh: Mesh, views: int = 8, *, view: Optional[View] = None,
           size: Tuple[int, int] = (512, 512), sorter: str = "sxmpvo", threads: int = 1,
           max_cycles: int = 16) -> CyclesReport:
    """Looks for visibility cycles (``visorder cycles``): `views` directions spread evenly on a
    sphere around the mesh, each once in perspective and once orthographic (2 x views views),
    or the one `view`; each cycle with its evidence, re-checked exactly."""
    return CyclesReport._from(_visorder._cycles(mesh, views, view, tuple(size), sorter, threads,
                                                max_cycles))
