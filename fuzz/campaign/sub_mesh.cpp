#include "campaign/sub_mesh.h"

#include "core/check.h"

namespace vo::campaign {

Mesh sub_mesh(const Mesh& mesh, const std::vector<int32_t>& cells) {
    std::vector<int32_t> new_id(mesh.num_points(), -1);
    for (int32_t c : cells) {
        VO_CHECK(c >= 0 && static_cast<std::size_t>(c) < mesh.num_cells());
        for (int32_t p : mesh.cell(static_cast<std::size_t>(c)))
            new_id[static_cast<std::size_t>(p)] = 0;
    }
    Mesh sub;
    sub.source = mesh.source;
    sub.scalar_name = mesh.scalar_name;
    sub.scalar_note = mesh.scalar_note;
    for (std::size_t p = 0; p < new_id.size(); ++p) {
        if (new_id[p] < 0) continue;
        new_id[p] = static_cast<int32_t>(sub.points.size());
        sub.points.push_back(mesh.points[p]);
        if (!mesh.point_scalars.empty()) sub.point_scalars.push_back(mesh.point_scalars[p]);
    }
    std::vector<int32_t> ids;
    for (int32_t c : cells) {
        ids.clear();
        for (int32_t p : mesh.cell(static_cast<std::size_t>(c)))
            ids.push_back(new_id[static_cast<std::size_t>(p)]);
        sub.add_cell(mesh.cell_types[static_cast<std::size_t>(c)], ids);
    }
    return sub;
}

} // namespace vo::campaign
