#!/usr/bin/env python3
"""Writes the seed corpora of the libFuzzer targets (docs/fuzzing.md) into fuzz/corpus/<target>/.

Every seed is small and hand-made here (no third-party data); a few files are copied from
meshes/ and tests/mesh/data/ (see those folders' README.md). Deterministic: running it again
rewrites the same bytes. Usage: python3 fuzz/corpus/make_seeds.py
"""
import os
import shutil
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def write(target, name, data):
    d = os.path.join(HERE, target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def copy(target, src, name):
    d = os.path.join(HERE, target)
    os.makedirs(d, exist_ok=True)
    shutil.copyfile(os.path.join(ROOT, src), os.path.join(d, name))


def be(fmt, values):
    return struct.pack(">" + fmt * len(values), *values)


# ---------------------------------------------------------------------------------------------
# VTK legacy
# ---------------------------------------------------------------------------------------------
TET = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
CUBE = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]  # corner x + 2y + 4z


def ascii_points(pts, kind="double"):
    return "POINTS %d %s\n" % (len(pts), kind) + "".join("%g %g %g\n" % p for p in pts)


def vtk_seeds():
    t = "fuzz_vtk"
    copy(t, "meshes/two_tets.vtk", "two_tets_42_ascii.vtk")
    copy(t, "meshes/mixed_cells.vtk", "mixed_cells_51_ascii.vtk")
    copy(t, "tests/mesh/data/vtk9_ascii_51.vtk", "vtk9_ascii_51.vtk")
    copy(t, "tests/mesh/data/vtk9_binary_42.vtk", "vtk9_binary_42.vtk")
    copy(t, "tests/mesh/data/vtk9_binary_51.vtk", "vtk9_binary_51.vtk")

    head = "# vtk DataFile Version %s\nseed\n%s\nDATASET UNSTRUCTURED_GRID\n"
    # One tet, classic layout, point and cell SCALARS with and without LOOKUP_TABLE.
    write(t, "tet_30_ascii_scalars.vtk",
          head % ("3.0", "ASCII") + ascii_points(TET, "float") +
          "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"
          "CELL_DATA 1\nSCALARS mat int 1\nLOOKUP_TABLE default\n7\n"
          "POINT_DATA 4\nSCALARS t double\n0.5 1.5 2.5 -3e-300\n")
    # A voxel, a line, a vertex, a polyvertex and a quad (skipped), version 2.0, FIELD cell data,
    # VECTORS and NORMALS point data.
    pts = CUBE + [(2, 0, 0), (2, 1, 0)]
    write(t, "voxel_lines_20_ascii.vtk",
          head % ("2.0", "ASCII") + ascii_points(pts) +
          "CELLS 5 23\n8 0 1 2 3 4 5 6 7\n2 1 8\n1 9\n4 0 1 8 9\n3 1 8 9\n"
          "CELL_TYPES 5\n11\n3\n1\n9\n2\n"
          "CELL_DATA 5\nFIELD FieldData 2\nmat 1 5 int\n1 2 3 4 5\nvec%20x 2 5 float\n"
          "0 1 2 3 4 5 6 7 8 9\n"
          "POINT_DATA 10\nVECTORS v float\n" + "1 0 0\n" * 10 +
          "NORMALS n double\n" + "0 0 1\n" * 10 +
          "SCALARS z double 1\nLOOKUP_TABLE default\n" + "".join("%d\n" % p[2] for p in pts))
    # 5.1 ASCII layout, METADATA, TENSORS, TEXTURE_COORDINATES, COLOR_SCALARS, LOOKUP_TABLE,
    # a dataset-level FIELD and GLOBAL_IDS.
    offs = [0, 4, 12]
    conn = [0, 1, 2, 3] + list(range(8))
    write(t, "hex_tet_51_ascii_attrs.vtk",
          head % ("5.1", "ASCII") + "FIELD FieldData 1\nTIME 1 1 double\n0.5\n" +
          ascii_points(CUBE) + "METADATA\nINFORMATION 0\n\n"
          "CELLS 3 12\nOFFSETS vtktypeint64\n" + " ".join(map(str, offs)) + "\n"
          "CONNECTIVITY vtktypeint64\n" + " ".join(map(str, conn)) + "\n"
          "CELL_TYPES 2\n10\n12\n"
          "CELL_DATA 2\nCOLOR_SCALARS c 3\n1 0 0\n0 1 0\nGLOBAL_IDS ids vtkIdType\n0 1\n"
          "POINT_DATA 8\nTENSORS tt float\n" + "1 0 0 0 1 0 0 0 1\n" * 8 +
          "TEXTURE_COORDINATES tc 2 float\n" + "0 1\n" * 8 +
          "SCALARS s float 1\nLOOKUP_TABLE lut\n" + "0 1 2 3 4 5 6 7\n"
          "METADATA\nCOMPONENT_NAMES\ns0\n\n"
          "LOOKUP_TABLE lut 2\n0 0 0 1\n1 1 1 1\n"
          "FIELD FieldData 2\nNULL_ARRAY\nw 1 8 double\n" + "0.25 " * 8 + "\n")
    # BINARY, classic layout: float points, int CELLS, double SCALARS, FIELD of several types.
    body = (head % ("4.2", "BINARY") + "POINTS 4 float\n").encode()
    body += be("f", [c for p in TET for c in p]) + b"\nCELLS 2 7\n"
    body += be("i", [4, 0, 1, 2, 3, 1, 2]) + b"\nCELL_TYPES 2\n" + be("i", [10, 1])
    body += b"\nCELL_DATA 2\nFIELD FieldData 3\nm 1 2 unsigned_char\n" + bytes([3, 250])
    body += b"\nq 1 2 short\n" + be("h", [-2, 7]) + b"\nb 1 2 bit\n" + bytes([0x80])
    body += b"\nPOINT_DATA 4\nSCALARS s double 1\nLOOKUP_TABLE default\n"
    body += be("d", [0.0, 1.0, 2.0, 3.0]) + b"\n"
    write(t, "tet_42_binary.vtk", body)
    # BINARY, 5.1 layout as vtk_bytes writes it (int64 offsets and ids), hexahedron + wedge +
    # pyramid, and 32-bit offsets in a second file.
    pts = CUBE + [(2, 0, 0), (2, 1, 0), (2, 0, 1), (2, 1, 1), (0.5, 0.5, 2)]
    conn = [0, 1, 3, 2, 4, 5, 7, 6, 1, 8, 5, 3, 9, 7, 4, 5, 7, 6, 12]
    offs = [0, 8, 14, 19]
    for kind, fmt in (("vtktypeint64", "q"), ("vtktypeint32", "i")):
        body = (head % ("5.1", "BINARY") + "POINTS %d double\n" % len(pts)).encode()
        body += be("d", [c for p in pts for c in p])
        body += ("\nCELLS %d %d\nOFFSETS %s\n" % (len(offs), len(conn), kind)).encode()
        body += be(fmt, offs) + ("\nCONNECTIVITY %s\n" % kind).encode() + be(fmt, conn)
        body += b"\nCELL_TYPES 3\n" + be("i", [12, 13, 14])
        body += b"\nPOINT_DATA 13\nSCALARS height double 1\nLOOKUP_TABLE default\n"
        body += be("d", [p[2] for p in pts])
        body += b"\nFIELD FieldData 1\nu%25 1 13 vtktypeuint16\n" + be("H", list(range(13)))
        body += b"\nCELL_DATA 3\nCOLOR_SCALARS rgb 4\n" + bytes(range(12)) + b"\n"
        write(t, "hex_wedge_pyr_51_binary_%s.vtk" % fmt, body)
    # Cell values near DBL_MAX averaged to points (the sums must not overflow).
    write(t, "cell_data_huge.vtk",
          head % ("4.2", "ASCII") + ascii_points(TET + [(1, 1, 1)]) +
          "CELLS 2 10\n4 0 1 2 3\n4 1 2 3 4\nCELL_TYPES 2\n10\n10\n"
          "CELL_DATA 2\nSCALARS big double\n1.7976931348623157e308 1.7e308\n")
    # Invalid: truncated binary block, a huge declared count, a bad cell type, a cell running
    # past its section, a missing section.
    write(t, "bad_truncated_binary.vtk", body[:150])  # inside the POINTS block
    write(t, "bad_huge_count.vtk", head % ("4.2", "ASCII") + "POINTS 99999999999 double\n0 0 0\n")
    write(t, "bad_cell_type.vtk",
          head % ("4.2", "ASCII") + ascii_points(TET) + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n99\n")
    write(t, "bad_cell_size.vtk",
          head % ("4.2", "ASCII") + ascii_points(TET) + "CELLS 1 5\n9 0 1 2 3\nCELL_TYPES 1\n10\n")
    write(t, "bad_no_cells.vtk", head % ("5.1", "ASCII") + ascii_points(TET))


# ---------------------------------------------------------------------------------------------
# AVS UCD
# ---------------------------------------------------------------------------------------------
def ucd_seeds():
    t = "fuzz_ucd"
    # spx.inp's shape: header, nodes, tets, one node data component.
    write(t, "tets_spx_like.inp",
          "5 2 1 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 1 1 1\n"
          "1 0 tet 1 2 3 4\n2 0 tet 2 3 4 5\n1 1\ndensity, g/cc\n"
          "1 0.5\n2 1.5\n3 2.5\n4 3.5\n5 4.5\n")
    # Comments, arbitrary node labels, every cell type, cell data with two components.
    pts = CUBE + [(2, 0, 0), (2, 1, 0), (2, 0, 1), (2, 1, 1), (0.5, 0.5, 2)]
    ids = [10 * (i + 1) for i in range(len(pts))]
    nodes = "".join("%d %g %g %g\n" % ((ids[i],) + p) for i, p in enumerate(pts))
    n = lambda *k: " ".join(str(ids[i]) for i in k)
    cells = ("7 3 hex %s\n8 3 prism %s\n9 4 pyr %s\n11 1 tet %s\n12 0 tri %s\n13 0 quad %s\n"
             "14 0 line %s\n15 0 pt %s\n") % (
        n(0, 1, 3, 2, 4, 5, 7, 6), n(1, 8, 5, 3, 9, 7), n(12, 4, 5, 7, 6), n(0, 1, 2, 4),
        n(0, 1, 2), n(0, 1, 3, 2), n(0, 1), n(12))
    cdata = "2 1 2\nmaterial, none\nvelocity, m/s\n" + "".join(
        "%d %d 0.5 -0.5\n" % (c, c) for c in (7, 8, 9, 11, 12, 13, 14, 15))
    write(t, "mixed_labels_celldata.inp",
          "# AVS UCD seed\n# labels are arbitrary\n%d 8 0 3 0\n" % len(pts) + nodes + cells + cdata)
    # Node data with two components (the second of size 2), then model data that is ignored.
    write(t, "nodedata_model.inp",
          "4 1 3 0 1\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n0 7 tet 0 1 2 3\n"
          "2 1 2\nt, K\nv, m/s\n0 1 0 0\n1 2 0 0\n2 3 0 0\n3 4 0 0\n1 1\nmodel, x\n0 9\n")
    # Cell data near -DBL_MAX.
    write(t, "cell_data_huge.inp",
          "5 2 0 1 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 1 1 1\n"
          "1 0 tet 1 2 3 4\n2 0 tet 2 3 4 5\n1 1\nm, x\n1 -1.7976931348623157e308\n2 -1e308\n")
    # Invalid: duplicate node id, undefined node, a header that is too short, extreme ids.
    write(t, "bad_duplicate_id.inp", "4 1 0 0 0\n1 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n1 0 tet 1 2 3 1\n")
    write(t, "bad_undefined_node.inp", "4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 0 tet 1 2 3 9\n")
    write(t, "bad_header.inp", "4 1 0\n")
    write(t, "extreme_ids.inp",
          "4 1 0 0 0\n-9223372036854775808 0 0 0\n9223372036854775807 1 0 0\n0 0 1 0\n"
          "1 0 0 1\n1 0 tet -9223372036854775808 9223372036854775807 0 1\n")


# ---------------------------------------------------------------------------------------------
# TetGen: NODE bytes, one NUL byte, ELE bytes (fuzz/targets/fuzz_tetgen.cpp)
# ---------------------------------------------------------------------------------------------
def tetgen_seeds():
    t = "fuzz_tetgen"
    with open(os.path.join(ROOT, "meshes/cube_tets.node"), "rb") as f:
        node = f.read()
    with open(os.path.join(ROOT, "meshes/cube_tets.ele"), "rb") as f:
        ele = f.read()
    write(t, "cube_tets_1based", node + b"\0" + ele)
    write(t, "tet_0based",
          "# 0-based, no attributes\n4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n\0"
          "1 4 0\n0 0 1 2 3\n")
    write(t, "tet10_attrs_markers",
          "5 3 2 1\n1 0 0 0 0.5 7 1\n2 1 0 0 1.5 7 0\n3 0 1 0 2.5 7 0\n4 0 0 1 3.5 7 1\n"
          "5 1 1 1 4.5 7 0\n\0# quadratic\n2 10 1\n1 1 2 3 4 1 2 3 4 1 2 -1\n"
          "2 2 3 4 5 2 3 4 5 2 3 2.5\n")
    write(t, "bad_node_sequence", "3 3\n1 0 0 0\n3 1 0 0\n2 0 1 0\n\0" "0 4\n")
    write(t, "bad_index", "4 3\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n\0" "1 4\n0 0 1 2 4\n")
    node = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
    ele = "1 4 0\n1 1 2 3 4\n"
    ele += "#" * (len(node) - len(ele) - 1) + "\n"  # equal halves
    write(t, "no_nul_halves", node + ele)


# ---------------------------------------------------------------------------------------------
# fuzz_mesh_sort: the byte layout of fuzz/targets/mesh_decoder.h
# ---------------------------------------------------------------------------------------------
def view(w, h, eye, scale, target, up, fovy, ortho, tile, up_coords=()):
    """up 0-6 picks an axis (mesh_decoder.h), 7 reads up_coords."""
    return bytes([w - 1, h - 1, *eye, scale - 1, *target, up, *up_coords, fovy - 5, ortho, tile])


def mesh_sort_seeds():
    t = "fuzz_mesh_sort"
    # Free meshes, integer coordinates 0..3 (mode 0): two tets sharing a face, seen from above.
    two_tets = bytes([5 - 4, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 2 - 1,
                      0, 0, 1, 2, 3, 0, 1, 2, 3, 4])
    write(t, "free_two_tets_persp", bytes([0x00]) + view(16, 16, (1, 1, 3), 3, (1, 1, 0), 2, 40, 0, 3) + two_tets +
          bytes([4]))  # and the power sort
    write(t, "free_two_tets_ortho", bytes([0x01]) + view(12, 9, (3, 0, 1), 2, (0, 1, 1), 4, 5, 31, 0) + two_tets)
    # Mode 1 (integers -8..7, byte % 16 - 8): a tet stack that overlaps in depth, MPVO only.
    stack = bytes([8 - 4] + [8, 8, 8, 10, 8, 8, 8, 10, 8, 8, 8, 10, 9, 9, 9, 11, 9, 9, 9, 11, 9, 9, 9, 11] + [3 - 1, 0, 0, 1, 2, 3, 1, 4, 5, 6, 7, 2, 0, 3, 5, 6])
    write(t, "free_stack_mpvo", bytes([0x12]) + view(8, 8, (8, 8, 15), 4, (8, 8, 8), 2, 60, 0, 5) + stack +
          bytes([2]))  # and the centroid sort
    # Grid meshes: 2x2x2 cubes of Kuhn tets, some jittered points and dropped tets, a hexahedron.
    jit = [0] * 27
    jit[13] = 1 + 27  # the centre point moves by (0, -1/2, -1/2)
    masks = [0, 0x21, 0, 0x80, 0, 0x3f, 0x02, 0]
    write(t, "grid_2x2x2_persp", bytes([0x08]) + view(16, 16, (3, 3, 3), 4, (2, 2, 2), 4, 45, 0, 4) +
          bytes([7] + jit + masks + [1]))  # and MPVONC
    write(t, "grid_2x2x2_ortho_forced", bytes([0x0d]) + view(16, 13, (0, 1, 3), 4, (2, 2, 2), 7, 30, 40, 1, (0, 1, 2)) +
          bytes([7] + jit + masks))
    # Eye inside the grid (coordinates in sixteenths, mode 2), one cube.
    write(t, "grid_eye_inside", bytes([0x28]) + view(10, 10, (16, 16, 16), 1, (40, 16, 16), 4, 90, 0, 6) +
          bytes([0, 5, 0, 0, 0, 0, 0, 0, 0, 0x10, 3]))  # and centroid-vtk
    # Raw doubles (mode 3): a tet with large and tiny coordinates.
    pts = [(0.0, 0.0, 0.0), (1e150, 0.0, 0.0), (0.0, 1e-150, 0.0), (0.0, 0.0, 3.0)]
    raw = b"".join(struct.pack("<ddd", *p) for p in pts)
    eye = struct.pack("<ddd", 0.25, 1e-151, 10.0)
    target = struct.pack("<ddd", 0.25, 0.0, 0.0)
    write(t, "free_raw_doubles", bytes([0x30, 15, 15]) + eye + bytes([0]) + target +
          bytes([2, 30, 0, 6]) + bytes([0]) + raw + bytes([0, 0, 0, 1, 2, 3]))


if __name__ == "__main__":
    vtk_seeds()
    ucd_seeds()
    tetgen_seeds()
    mesh_sort_seeds()
