#pragma once
// The `--tf TF` argument: a transfer-function JSON file, inline JSON ('{...}'), or a preset name
// (default, grey, helix) scaled to the mesh's scalar range, with extinction scaled so that
// the mesh's diagonal is at most about 4 optical depths. Default: "default".
#include "mesh/mesh.h"
#include "render/transfer_function.h"

#include <string>

namespace vo::cli {

TransferFunction resolve_tf(const std::string& text, const Mesh& mesh, const std::string& command);
// The scalar range of the mesh's field ([0, 1] for a constant field).
std::pair<double, double> scalar_range(const Mesh& mesh);

} // namespace vo::cli
