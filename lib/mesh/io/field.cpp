#include "mesh/io/field.h"

#include "core/check.h"
#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vo::io {

bool FieldPicker::wants(const Scanner& at, Location loc, const std::string& name,
                        int64_t components) {
    if (seen_.size() < 16) seen_.push_back(name);
    if (!wanted_.empty()) {
        if (name != wanted_) return false;
        if (components != 1) {
            at.fail("array " + quoted(name) + " has " + std::to_string(components) +
                    " components: the rendered field must be a single-component array");
        }
        return !slot(loc).present;
    }
    return components == 1 && !slot(loc).present;
}

void FieldPicker::keep(Location loc, const std::string& name, std::vector<double> values) {
    Kept& k = slot(loc);
    k.present = true;
    k.name = name;
    k.values = std::move(values);
}

void FieldPicker::apply(Mesh& mesh) {
    if (point_.present) {
        VO_CHECK(point_.values.size() == mesh.num_points());
        mesh.point_scalars = std::move(point_.values);
        mesh.scalar_name = point_.name;
        mesh.scalar_note = "point scalar " + quoted(point_.name);
        return;
    }
    if (cell_.present) {
        VO_CHECK(cell_.values.size() == static_cast<std::size_t>(mesh.file_cell_count));
        mesh.point_scalars = spread_cell_values(mesh, cell_.values);
        mesh.scalar_name = cell_.name;
        mesh.scalar_note = "cell scalar " + quoted(cell_.name) + " averaged to points";
        return;
    }
    if (!wanted_.empty()) {
        std::string list;
        for (const std::string& s : seen_) list += (list.empty() ? "" : ", ") + quoted(s);
        throw InputError(mesh.source, "",
                         "no point or cell array named " + quoted(wanted_) +
                             " (arrays: " + (list.empty() ? std::string("none") : list) + ")");
    }
    mesh.point_scalars.clear();
    mesh.scalar_name.clear();
    mesh.scalar_note = "no scalar in the file: constant field";
}

std::vector<double> spread_cell_values(const Mesh& mesh, std::span<const double> per_file_cell) {
    auto value = [&](std::size_t c) {
        return per_file_cell[static_cast<std::size_t>(mesh.file_id(c))];
    };
    // Finite values above 2^960 could overflow the sums: then every value is scaled by 2^-64
    // (exact, but for values below 2^-958, which lose bits) and the means are scaled back,
    // clamped to the finite range against rounding past DBL_MAX. Otherwise shift = 0 and the
    // means are the plain ones.
    double max_abs = 0;
    for (std::size_t c = 0; c < mesh.num_cells(); ++c)
        max_abs = std::max(max_abs, std::fabs(value(c)));
    const int shift = max_abs > 0x1p960 ? 64 : 0;
    std::vector<double> sum(mesh.num_points(), 0.0);
    std::vector<int32_t> uses(mesh.num_points(), 0);
    double mean = 0;
    for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
        const double v = std::ldexp(value(c), -shift);
        mean += v;
        for (int32_t p : mesh.cell(c)) {
            sum[static_cast<std::size_t>(p)] += v;
            ++uses[static_cast<std::size_t>(p)];
        }
    }
    // Points no stored cell uses get the mean over the stored cells: inside the field's range.
    if (mesh.num_cells() > 0) mean /= static_cast<double>(mesh.num_cells());
    const double big = std::numeric_limits<double>::max();
    for (std::size_t p = 0; p < sum.size(); ++p)
        sum[p] = std::clamp(std::ldexp(uses[p] > 0 ? sum[p] / uses[p] : mean, shift), -big, big);
    return sum;
}

} // namespace vo::io
