"""The results of sort(), verify() and cycles() as plain, immutable objects.

Cells are named by the mesh's own cell ids (the file's or the arrays' 0-based cell index,
skipped lower-dimensional cells counted), triangles by their point ids, pixels as (i, j): column
i from the left, row j from the top. The fields and their names are those of the command line's
JSON reports (``visorder sort --json``, ``visorder verify --json``).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional, Tuple

import numpy as np

Triangle = Tuple[int, int, int]


@dataclass(frozen=True)
class Relation:
    """One relation ``behind < front`` (``front`` occludes ``behind``) with its evidence.

    kind "mpvo": an arrow across the shared ``triangle``; kind "pn": the ray of ``pixel`` leaves
    ``front`` through ``front_cell_exit_triangle`` and enters ``behind`` through
    ``behind_cell_entry_triangle`` (a ray-gap between two exterior faces)."""

    kind: str
    behind: int
    front: int
    triangle: Optional[Triangle] = None
    pixel: Optional[Tuple[int, int]] = None
    front_cell_exit_triangle: Optional[Triangle] = None
    behind_cell_entry_triangle: Optional[Triangle] = None

    @classmethod
    def _from(cls, d: dict) -> "Relation":
        return cls(**d)

    def __str__(self) -> str:
        head = f"cell {self.behind} < cell {self.front}"
        if self.kind == "mpvo":
            return head + (f": MPVO arrow across their shared triangle {self.triangle}"
                           if self.triangle else ": MPVO arrow")
        s = head + ": PN" + (f" at pixel {self.pixel}" if self.pixel else "")
        if self.front_cell_exit_triangle and self.behind_cell_entry_triangle:
            s += (f": its ray leaves cell {self.front} through exterior triangle "
                  f"{self.front_cell_exit_triangle} and enters cell {self.behind} through "
                  f"exterior triangle {self.behind_cell_entry_triangle}")
        return s


@dataclass(frozen=True)
class Cycle:
    """A visibility cycle ``cells[0] < cells[1] < ... < cells[0]`` (each behind the next);
    ``steps[k]`` is the evidence of ``cells[k] < cells[k + 1]``. ``verified``: every step was
    re-checked with exact predicates."""

    cells: Tuple[int, ...]
    steps: Tuple[Relation, ...]
    component_size: int
    verified: bool

    @classmethod
    def _from(cls, d: dict) -> "Cycle":
        return cls(tuple(d["cells"]), tuple(Relation._from(s) for s in d["steps"]),
                   d["component_size"], d["verified"])

    def __str__(self) -> str:
        chain = " < ".join(str(c) for c in self.cells + self.cells[:1])
        status = "verified exactly" if self.verified else "NOT verified"
        return f"{chain} ({len(self.cells)} cells, component of {self.component_size}, {status})"


def _mesh_check(m: Optional[dict]) -> Optional[dict]:
    if m is None:
        return None
    return dict(m, examples=tuple((a, b, kind, tuple(tri)) for a, b, kind, tri in m["examples"]))


def _cycles_fields(d: dict) -> dict:
    return dict(cyclic=d["cyclic"], cyclic_components=d["cyclic_components"],
                cycles=tuple(Cycle._from(c) for c in d["cycles"]),
                broken_relations=d["broken_relations"],
                broken=tuple(Relation._from(b) for b in d["broken"]))


@dataclass(frozen=True, eq=False)
class SortResult:
    """A back-to-front order of all cells (``order``: int64 cell ids, first composited first),
    the paper's Table 1/3 figures (``stats``, the keys of ``visorder sort --json``), and the
    visibility cycles found with their evidence and the relations broken to complete the
    order."""

    order: np.ndarray
    stats: dict
    sorter: str
    guarantee: str
    cyclic: bool
    cyclic_components: int
    cycles: Tuple[Cycle, ...]
    broken_relations: int
    broken: Tuple[Relation, ...]

    @classmethod
    def _from(cls, d: dict) -> "SortResult":
        return cls(order=d["order"], stats=d["stats"], sorter=d["sorter"],
                   guarantee=d["guarantee"], **_cycles_fields(d))


@dataclass(frozen=True)
class Violation:
    """Pixel (i, j) meets ``near_cell`` nearer along its ray than ``far_cell``, yet the order
    composites ``near_cell`` first (back to front needs ``far_cell`` first)."""

    i: int
    j: int
    near_cell: int
    far_cell: int

    def __str__(self) -> str:
        return (f"pixel ({self.i}, {self.j}): cell {self.near_cell} is nearer than cell "
                f"{self.far_cell} but composited before it")


@dataclass(frozen=True)
class ImageError:
    """The software renderer's image in the order against the oracle's reference image."""

    max_abs: float
    rmse: float
    pixels_over_1e5: int
    pixels_differing: int
    first_pixel_over_1e5: Optional[Tuple[int, int]]

    @classmethod
    def _from(cls, d: Optional[dict]) -> Optional["ImageError"]:
        if d is None:
            return None
        return cls(d["max_abs"], d["rmse"], d["pixels_over_1e-5"], d["pixels_differing"],
                   d["first_pixel_over_1e-5"])


@dataclass(frozen=True, eq=False)
class VerifyResult:
    """One order checked against the exact ray-per-pixel oracle for one view.

    ``violating_pixels``: pixels where a nearer cell is composited before a farther one
    (``violations`` lists the first few); ``image_error``: the renderer in this order against the
    oracle's image (None with images=False); ``overlaps``: pairs of segments the oracle found
    overlapping exactly (cells that overlap: no order can be right there; 0 for a valid mesh),
    ``overlap_examples`` the first few as (i, j, cell, cell) in the file's ids; ``mesh_check``:
    the exact overlap test of the whole mesh when it ran (None otherwise), a dict with
    ``pairs``, ``examples`` as (cell, cell, "crossing" or "coincident", exterior triangle's point
    ids), ``unchecked_cells`` and ``seconds``;
    the cycles of the sorter when the order was a sorter's; ``ignored_cells``: ids of skipped
    lower-dimensional cells the order contained. ``passed``: the command line's PASS (no
    violation, no overlapping cells, the image within 1e-5, an acyclic view); ``failed``: what
    failed, in the command line's words."""

    pixels: int
    covered_pixels: int
    violating_pixels: int
    violating_pairs: int
    violations: Tuple[Violation, ...]
    image_error: Optional[ImageError]
    overlaps: int
    overlap_examples: Tuple[Tuple[int, int, int, int], ...]
    mesh_check: Optional[dict]
    failed: Tuple[str, ...]
    sorter: Optional[str]
    ignored_cells: int
    cyclic: bool
    cyclic_components: int
    cycles: Tuple[Cycle, ...]
    broken_relations: int
    broken: Tuple[Relation, ...]
    oracle_stats: dict = field(repr=False)
    times_s: dict = field(repr=False)
    rendered: Optional[np.ndarray] = field(default=None, repr=False)
    reference: Optional[np.ndarray] = field(default=None, repr=False)

    @property
    def passed(self) -> bool:
        """The command line's PASS: no violation, no overlapping cells, the image within 1e-5
        of the oracle's (when images were made), an acyclic view; ``failed`` names what is
        not."""
        return not self.failed

    @classmethod
    def _from(cls, d: dict) -> "VerifyResult":
        return cls(pixels=d["pixels"], covered_pixels=d["covered_pixels"],
                   violating_pixels=d["violating_pixels"], violating_pairs=d["violating_pairs"],
                   violations=tuple(Violation(*v) for v in d["violations"]),
                   image_error=ImageError._from(d["image_error"]), overlaps=d["overlaps"],
                   overlap_examples=tuple(tuple(o) for o in d["overlap_examples"]),
                   mesh_check=_mesh_check(d["mesh_check"]), failed=tuple(d["failed"]),
                   sorter=d["sorter"], ignored_cells=d["ignored_cells"],
                   oracle_stats=d["oracle"], times_s=d["times_s"], rendered=d.get("rendered"),
                   reference=d.get("reference"), **_cycles_fields(d))

    def summary(self) -> str:
        """A few lines as ``visorder verify`` prints them."""
        lines = [f"pixels covered: {self.covered_pixels} of {self.pixels}",
                 f"order violations: {self.violating_pixels} pixels "
                 f"({self.violating_pairs} segment pairs)"]
        lines += ["  " + str(v) for v in self.violations]
        if self.image_error:
            e = self.image_error
            lines.append(f"image error: max {e.max_abs:.3g}, RMSE {e.rmse:.3g}, "
                         f"{e.pixels_over_1e5} pixels over 1e-5")
        lines.append("cycles: " + (f"{len(self.cycles)} reported" if self.cyclic else "none"))
        lines.append("PASS" if self.passed else "FAIL")
        return "\n".join(lines)


@dataclass(frozen=True, eq=False)
class ViewCycles:
    """The cycles of one view of a cycles() report."""

    label: str
    view: Any
    eye_direction: Optional[Tuple[float, float, float]]
    pn_relations: int
    time_s: float
    cyclic: bool
    cyclic_components: int
    cycles: Tuple[Cycle, ...]
    broken_relations: int
    broken: Tuple[Relation, ...]

    @classmethod
    def _from(cls, d: dict) -> "ViewCycles":
        return cls(label=d["label"], view=d["view"], eye_direction=d["eye_direction"],
                   pn_relations=d["pn_relations"], time_s=d["time_s"], **_cycles_fields(d))


@dataclass(frozen=True, eq=False)
class CyclesReport:
    """``visorder cycles``: the views examined, which were cyclic, and ``cell_views``: for each
    cell in a reported witness cycle, in how many views (cell id -> count)."""

    views: Tuple[ViewCycles, ...]
    cyclic_views: int
    cell_views: dict
    sorter: str

    @classmethod
    def _from(cls, d: dict) -> "CyclesReport":
        return cls(tuple(ViewCycles._from(v) for v in d["views"]), d["cyclic_views"],
                   d["cell_views"], d["sorter"])
