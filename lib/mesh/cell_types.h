#pragma once
// The volume cell types of a zoo mesh (VTK numbering) and their face tables. Faces are listed
// outward for a positively oriented cell in VTK's vertex conventions (vtkTetra, vtkHexahedron,
// vtkWedge, vtkPyramid), so that a positively oriented cell has positive closed volume.
#include <cstdint>
#include <optional>

namespace vo {

enum class CellType : uint8_t { tetra = 10, hexahedron = 12, wedge = 13, pyramid = 14 };

struct CellFaceTable {
    int vertex_count;
    int face_count;
    int face_size[6];
    int face[6][4];
};

const CellFaceTable& face_table(CellType t);
inline int vertex_count(CellType t) {
    return face_table(t).vertex_count;
}
const char* to_string(CellType t);

// The volume cell type of a VTK type number, if it is one.
std::optional<CellType> volume_cell_type(int vtk_type);
// The number of vertices of a lower-dimensional VTK cell type that readers skip (1 vertex,
// 3 line, 5 triangle, 8 pixel, 9 quad ...): 0 for variable-size types (2, 4, 6, 7), -1 for
// types visorder does not know (invalid input).
int skipped_cell_vertex_count(int vtk_type);
// A short name of any known VTK type number ("line", "quad" ...), or nullptr.
const char* vtk_type_name(int vtk_type);

// The canonical split of a quad (v0 v1 v2 v3, cyclic) into two triangles both neighbours agree
// on: the diagonal through the vertex with the smallest id. Writes the corner indices (0..3) of
// the two triangles, keeping the quad's orientation.
void split_quad(const int32_t ids[4], int tri[2][3]);

} // namespace vo
