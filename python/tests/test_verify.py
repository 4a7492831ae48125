"""verify(): VTK's vtkCellCenterDepthSort from a vtkCamera is caught on the helix, SXMPVO's order
passes with an image bit-identical to the oracle's; orders in VTK's cell ids; errors mapped to
Python exceptions; concurrent calls."""
import json
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import visorder
from conftest import read_vtk_grid, vtk_camera, vtk_or_skip, vtk_sort

DIRECTIONS = [(0, 1, 0.3), (-0.3, -0.5, 0.8)]


@pytest.mark.parametrize("direction", DIRECTIONS)
def test_vtk_sort_on_the_helix_has_violations_sxmpvo_has_none(helix_path, direction):
    vtk_or_skip()
    grid = read_vtk_grid(helix_path)
    mesh = visorder.from_vtk(grid)
    view = visorder.View.auto(mesh, direction, (128, 96))
    camera = vtk_camera(json.loads(view.to_json()))
    assert visorder.View.from_vtk_camera(camera, 128, 96) == view
    vtk_order = vtk_sort(grid, camera)
    assert len(vtk_order) == grid.GetNumberOfCells()

    theirs = visorder.verify(mesh, view, vtk_order)
    assert not theirs.passed and theirs.violating_pixels > 0
    assert len(theirs.violations) == min(10, theirs.violating_pixels) or \
        len(theirs.violations) == 10
    position = {int(c): k for k, c in enumerate(vtk_order)}
    for v in theirs.violations:  # each listed violation: the nearer cell really comes first
        assert position[v.near_cell] < position[v.far_cell]
        assert 0 <= v.i < 128 and 0 <= v.j < 96
    assert theirs.image_error.pixels_over_1e5 > 0

    ours = visorder.verify(mesh, view, visorder.sort(mesh, view))
    assert ours.passed and ours.violating_pixels == 0 and ours.violations == ()
    assert ours.image_error.pixels_differing == 0 and ours.image_error.max_abs == 0
    assert ours.overlaps == 0 and ours.covered_pixels == theirs.covered_pixels > 0


def test_vtk_order_of_a_grid_with_boundary_triangles(helix_path):
    """VTK's sorts order every cell of a grid; the ids of lower-dimensional cells are ignored
    and counted (SPEC section 3)."""
    vtk_or_skip()
    from vtkmodules.vtkCommonCore import vtkIdList

    grid = read_vtk_grid(helix_path)
    tri = vtkIdList()
    for i in (0, 1, 2):
        tri.InsertNextId(i)
    grid.InsertNextCell(5, tri)  # a boundary marker triangle, as real files have
    mesh = visorder.from_vtk(grid)
    assert mesh.skipped == {5: 1} and mesh.file_cell_count == mesh.num_cells + 1
    view = visorder.View.auto(mesh, DIRECTIONS[0], (64, 48))
    result = visorder.verify(mesh, view, vtk_sort(grid, vtk_camera(json.loads(view.to_json()))),
                             images=False)
    assert result.ignored_cells == 1 and result.image_error is None


def test_render_keep_images_and_summary(helix):
    view = visorder.View.auto(helix, DIRECTIONS[1], (48, 40))
    r = visorder.verify(helix, view, "centroid", keep_images=True)
    assert r.rendered.shape == r.reference.shape == (40, 48, 4)
    assert np.array_equal(r.reference, visorder.oracle(helix, view))
    assert np.array_equal(r.rendered, visorder.render(helix, view, "centroid"))
    assert "FAIL" in r.summary() and str(r.violations[0]) in r.summary()


@pytest.mark.parametrize("order, fragment", [
    ([0, 0], "cell id 0 appears twice"),
    ([-1], "cell id -1 is out of range"),
    ([10 ** 9], "out of range"),
    ([0, 1], "cells are missing"),
    (np.zeros((2, 2), dtype=int), "one-dimensional"),
    (np.array([0.5]), "integer data type"),
])
def test_bad_orders_are_invalid_input(helix, order, fragment):
    view = visorder.View.auto(helix, DIRECTIONS[0], (16, 16))
    with pytest.raises(visorder.InvalidInput, match=fragment) as e:
        visorder.verify(helix, view, order)
    assert str(e.value).startswith("order")
    with pytest.raises(ValueError, match=fragment):
        visorder.render(helix, view, order)


def test_errors_map_to_python_exceptions(helix, tmp_path):
    view = visorder.View.auto(helix, DIRECTIONS[0], (16, 16))
    with pytest.raises(ValueError, match="unknown sorter 'bogo'"):
        visorder.sort(helix, view, "bogo")
    with pytest.raises(ValueError, match="threads"):
        visorder.sort(helix, view, threads=-1)
    with pytest.raises(ValueError, match="needs no order"):
        visorder.render(helix, view, "sxmpvo", mode="xray")
    with pytest.raises(ValueError):
        visorder.render(helix, view, tf="no-such-preset")
    with pytest.raises(visorder.InvalidInput, match="tf"):
        visorder.render(helix, view, tf={"points": [[0, 2, 0, 0, 1]]})  # colour above 1
    with pytest.raises(visorder.InvalidInput, match="exceeds the limit"):
        view.replace(width=100000, height=100000)
    # the library's resource errors (exit 4 on the command line): here a file it cannot write
    with pytest.raises(visorder.ResourceLimit) as e:
        helix.write(str(tmp_path / "no-such-folder" / "out.vtk"))
    assert isinstance(e.value, MemoryError) and "no-such-folder" in str(e.value)


def test_transfer_function_forms_agree(helix):
    view = visorder.View.auto(helix, DIRECTIONS[0], (32, 24))
    points = [[0, 0, 0.5, 0, 2.0], [1, 1, 0.2, 0, 0.5]]
    a = visorder.oracle(helix, view, tf=points)
    b = visorder.oracle(helix, view, tf={"points": points})
    c = visorder.oracle(helix, view, tf=json.dumps({"points": points}))
    assert np.array_equal(a, b) and np.array_equal(a, c) and a[..., 3].max() > 0


def test_concurrent_calls_on_one_mesh_agree(gen):
    """The lazily built topology, sorters and oracle are shared safely between threads (the GIL
    is released during the work)."""
    mesh = visorder.read(str(gen("helix", cells=3000)))  # a fresh mesh: nothing built yet
    views = [visorder.View.auto(mesh, d, (40, 40)) for d in DIRECTIONS * 3]
    with ThreadPoolExecutor(4) as pool:
        orders = list(pool.map(lambda v: visorder.sort(mesh, v).order, views))
        checks = list(pool.map(lambda v: visorder.verify(mesh, v, "centroid"), views))
    for k, v in enumerate(views):
        assert np.array_equal(orders[k], visorder.sort(mesh, v).order)
        assert checks[k].violating_pixels == visorder.verify(mesh, v, "centroid").violating_pixels


def test_threads_give_the_same_results(helix):
    view = visorder.View.auto(helix, DIRECTIONS[1], (64, 64))
    one, two = visorder.sort(helix, view, threads=1), visorder.sort(helix, view, threads=2)
    assert np.array_equal(one.order, two.order)
    assert np.array_equal(visorder.oracle(helix, view, threads=1),
                          visorder.oracle(helix, view, threads=0))


def test_overlap_no_pixel_ray_sees_fails_by_the_mesh_check():
    """Two tetrahedra overlapping in a sliver near a corner: no pixel centre of a 16x16 view
    meets it, so only the exact test of the whole mesh (on by default for small meshes) can say
    the mesh is invalid; check=False leaves the rays' evidence alone."""
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1],
                       [0.999, 0.0003, 0.0003], [2, 0, 0], [1, 1, 0], [1, 0, 1]], dtype=float)
    mesh = visorder.Mesh(points, (np.array([0, 4, 8]), np.arange(8)), np.array([10, 10]))
    view = visorder.View.auto(mesh, (1, 1, 1), (16, 16))
    r = visorder.verify(mesh, view)
    assert r.overlaps == 0  # the rays miss it
    assert r.mesh_check["pairs"] == 1 and not r.passed
    assert "overlapping cells (the mesh is invalid)" in r.failed
    a, b, kind, tri = r.mesh_check["examples"][0]
    assert {a, b} == {0, 1} and kind == "crossing" and len(tri) == 3
    assert visorder.verify(mesh, view, check=False).mesh_check is None
    ok = visorder.verify(visorder.Mesh(points[:4], (np.array([0, 4]), np.arange(4)),
                                       np.array([10])), view)
    assert ok.mesh_check["pairs"] == 0 and ok.passed
