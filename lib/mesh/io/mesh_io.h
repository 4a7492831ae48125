#pragma once
// Mesh files in and out (SPEC §3): VTK legacy unstructured grids (.vtk, ASCII and BINARY,
// versions 2.0 to 5.1, classic CELLS and 5.1 OFFSETS/CONNECTIVITY layouts), AVS UCD (.inp,
// ASCII) and TetGen .node/.ele pairs in; VTK legacy BINARY out.
//
// Reading is exact: coordinates and values are parsed to the nearest double (std::from_chars)
// or converted exactly from float/integer binary data. Only volume cells (tetra, hexahedron,
// wedge, pyramid; voxels become hexahedra) are stored; lower-dimensional cells are counted in
// Mesh::skipped_by_vtk_type, noted in Mesh::notices, and every stored cell keeps its file index
// (Mesh::file_cell_ids, empty when nothing was skipped). Every malformed, truncated or
// oversized input throws InputError(source, "line N" | "byte B" | "cell K", what) (exit 3).
//
// The rendered field (SPEC §3): ReadOptions::scalar names a single-component point or cell
// array (a point array wins a tie); without a name it is the file's first single-component
// point array, else its first single-component cell array. A cell array is spread to points by
// averaging over the stored cells using each point (points no volume cell uses get the mean of
// all stored cells' values). With no
// candidate the field is constant: point_scalars stays empty and scalar_note says so.
#include "core/limits.h"
#include "mesh/mesh.h"

#include <string>
#include <string_view>
#include <vector>

namespace vo {

struct ReadOptions {
    std::string scalar; // --scalar NAME; empty: the first point scalar
    Limits limits;
};

// Reads a mesh, dispatching on the extension (case-insensitive): .vtk, .inp, .node or .ele
// (both BASE.node and BASE.ele are read). Unknown extensions, unreadable files and files larger
// than Limits::max_bytes are InputErrors; the file's bytes count against max_bytes while the
// mesh is built.
Mesh read_mesh(const std::string& path, const ReadOptions& options = {});

// In-memory readers (tests, fuzzing). `source` names the input in messages and Mesh::source.
Mesh read_vtk(std::string_view bytes, const std::string& source, const ReadOptions& options = {});
Mesh read_ucd(std::string_view bytes, const std::string& source, const ReadOptions& options = {});
// `source` is the base name: messages name source + ".node" or source + ".ele". Node indices are
// 0- or 1-based, following the node file's first id; the first node attribute is the point
// scalar "node_attr_0" (further ones node_attr_1...), element attributes are the cell arrays
// "ele_attr_0"...; 10-node tetrahedra keep their 4 corners.
Mesh read_tetgen(std::string_view node, std::string_view ele, const std::string& source,
                 const ReadOptions& options = {});

struct NamedArray {
    std::string name;
    std::vector<double> values;
};

struct VtkWriteOptions {
    std::string title;                  // line 2 of the file ("visorder mesh" if empty)
    std::vector<NamedArray> cell_data;  // one value per stored cell
    std::vector<NamedArray> point_data; // one value per point
};

// VTK legacy 5.1 BINARY (big-endian): POINTS double, CELLS + OFFSETS/CONNECTIVITY vtktypeint64,
// CELL_TYPES, the point scalar as SCALARS (named mesh.scalar_name, or "scalar"), the extra
// arrays as FIELD arrays of doubles. Cells are written in mesh order, so the written file's cell
// ids are 0..num_cells()-1. Exact: read_vtk gives back the same points, cells, types and
// scalars bit for bit. Array names must be non-empty; blanks and '%' are written %XX-encoded as
// VTK does. An array of the wrong length is an InputError naming it.
std::string vtk_bytes(const Mesh& mesh, const VtkWriteOptions& options = {});
// Writes vtk_bytes() to a temporary file next to `path` and renames it over `path`, so that a
// partially written file never carries the target's name. Failures throw ResourceError.
void write_vtk(const Mesh& mesh, const std::string& path, const VtkWriteOptions& options = {});

} // namespace vo
