#include "mesh/cell_types.h"

#include "core/check.h"

namespace vo {

namespace {
// vtkTetra::faces etc.: outward for positive orientation.
constexpr CellFaceTable kTetra{4, 4, {3, 3, 3, 3}, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}};
constexpr CellFaceTable kHexahedron{
    8,
    6,
    {4, 4, 4, 4, 4, 4},
    {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
constexpr CellFaceTable kWedge{
    6, 5, {3, 3, 4, 4, 4}, {{0, 1, 2}, {3, 5, 4}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}}};
constexpr CellFaceTable kPyramid{
    5, 5, {4, 3, 3, 3, 3}, {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}};
} // namespace

const CellFaceTable& face_table(CellType t) {
    switch (t) {
    case CellType::tetra:
        return kTetra;
    case CellType::hexahedron:
        return kHexahedron;
    case CellType::wedge:
        return kWedge;
    case CellType::pyramid:
        return kPyramid;
    }
    VO_CHECK_MSG(false, "unknown cell type");
    return kTetra;
}

const char* to_string(CellType t) {
    switch (t) {
    case CellType::tetra:
        return "tetra";
    case CellType::hexahedron:
        return "hexahedron";
    case CellType::wedge:
        return "wedge";
    case CellType::pyramid:
        return "pyramid";
    }
    return "?";
}

std::optional<CellType> volume_cell_type(int vtk_type) {
    switch (vtk_type) {
    case 10:
        return CellType::tetra;
    case 12:
        return CellType::hexahedron;
    case 13:
        return CellType::wedge;
    case 14:
        return CellType::pyramid;
    default:
        return std::nullopt;
    }
}

int skipped_cell_vertex_count(int vtk_type) {
    switch (vtk_type) {
    case 1:
        return 1; // vertex
    case 2:
        return 0; // poly vertex
    case 3:
        return 2; // line
    case 4:
        return 0; // poly line
    case 5:
        return 3; // triangle
    case 6:
        return 0; // triangle strip
    case 7:
        return 0; // polygon
    case 8:
        return 4; // pixel
    case 9:
        return 4; // quad
    case 21:
        return 3; // quadratic edge
    case 22:
        return 6; // quadratic triangle
    case 23:
        return 8; // quadratic quad
    default:
        return -1;
    }
}

const char* vtk_type_name(int vtk_type) {
    switch (vtk_type) {
    case 1:
        return "vertex";
    case 2:
        return "poly_vertex";
    case 3:
        return "line";
    case 4:
        return "poly_line";
    case 5:
        return "triangle";
    case 6:
        return "triangle_strip";
    case 7:
        return "polygon";
    case 8:
        return "pixel";
    case 9:
        return "quad";
    case 10:
        return "tetra";
    case 11:
        return "voxel";
    case 12:
        return "hexahedron";
    case 13:
        return "wedge";
    case 14:
        return "pyramid";
    case 21:
        return "quadratic_edge";
    case 22:
        return "quadratic_triangle";
    case 23:
        return "quadratic_quad";
    default:
        return nullptr;
    }
}

void split_quad(const int32_t ids[4], int tri[2][3]) {
    int k = 0;
    for (int i = 1; i < 4; ++i)
        if (ids[i] < ids[k]) k = i;
    tri[0][0] = k, tri[0][1] = (k + 1) % 4, tri[0][2] = (k + 2) % 4;
    tri[1][0] = k, tri[1][1] = (k + 2) % 4, tri[1][2] = (k + 3) % 4;
}

} // namespace vo
