#include "tf_arg.h"

#include "core/error.h"
#include "view_arg.h"

#include <algorithm>

namespace vo::cli {

std::pair<double, double> scalar_range(const Mesh& mesh) {
    if (mesh.point_scalars.empty()) return {0.0, 1.0};
    auto [lo, hi] = std::minmax_element(mesh.point_scalars.begin(), mesh.point_scalars.end());
    return {*lo, *hi > *lo ? *hi : *lo + 1.0};
}

TransferFunction resolve_tf(const std::string& text, const Mesh& mesh, const std::string& command) {
    if (!text.empty() && text.front() == '{') return TransferFunction::parse(text, "--tf");
    if (text.find('.') != std::string::npos || text.find('/') != std::string::npos)
        return TransferFunction::parse(read_text_file(text, 1 << 20), text);
    auto [lo, hi] = scalar_range(mesh);
    // Presets scale extinction to the mesh: at most about 4 optical depths across its diagonal.
    double diag = mesh.bounds().diagonal();
    double tau_max = diag > 0 ? 4.0 / diag : 1.0;
    (void)command;
    return preset_tf(text, lo, hi, tau_max);
}

} // namespace vo::cli
