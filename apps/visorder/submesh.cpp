#include "submesh.h"

namespace vo::cli {

Mesh submesh(const Mesh& mesh, const std::vector<int32_t>& cells) {
    Mesh sub;
    sub.source = mesh.source;
    sub.scalar_name = mesh.scalar_name;
    sub.scalar_note = mesh.scalar_note;
    std::vector<int32_t> new_id(mesh.num_points(), -1);
    std::vector<int32_t> ids;
    for (int32_t c : cells) {
        ids.clear();
        for (int32_t p : mesh.cell(static_cast<std::size_t>(c))) {
            int32_t& q = new_id[static_cast<std::size_t>(p)];
            if (q < 0) {
                q = static_cast<int32_t>(sub.points.size());
                sub.points.push_back(mesh.points[static_cast<std::size_t>(p)]);
                if (!mesh.point_scalars.empty())
                    sub.point_scalars.push_back(mesh.point_scalars[static_cast<std::size_t>(p)]);
            }
            ids.push_back(q);
        }
        sub.add_cell(mesh.cell_types[static_cast<std::size_t>(c)], ids);
    }
    return sub;
}

} // namespace vo::cli
