#include "campaign/truth.h"

#include "core/error.h"
#include "families/sticks.h"

namespace vo::campaign {

const char* to_string(TruthKind k) {
    switch (k) {
    case TruthKind::acyclic:
        return "acyclic";
    case TruthKind::cyclic:
        return "cyclic";
    case TruthKind::unknown:
        break;
    }
    return "unknown";
}

TruthKind parse_truth_kind(const std::string& s) {
    for (TruthKind k : {TruthKind::unknown, TruthKind::acyclic, TruthKind::cyclic})
        if (s == to_string(k)) return k;
    throw UsageError("unknown ground truth '" + s + "' (unknown, acyclic, cyclic)");
}

namespace {

// The registry on main has no ground-truth accessors yet: until they land (branch families2),
// the one family with a stated truth is sticks (sticks.h: cyclic from orthographic views along
// -z and +z). Those directions are offered as special views, without the claim that a pixel ray
// runs through every crossing at this image size: the cycle checks then rest on the oracle's
// lists (no order consistent with them) alone.
CaseTruth sticks_truth(const Mesh& mesh, int width, int height) {
    CaseTruth t;
    t.kind = TruthKind::cyclic;
    t.reason = "sticks overlap cyclically around the ring (sticks_cyclic_view_dirs)";
    int k = 0;
    for (const Vec3& dir : families::sticks_cyclic_view_dirs()) {
        View v = framed_view(mesh.bounds(), dir, width, height, Projection::orthographic);
        t.views.push_back({"ring-axis-" + std::to_string(k++),
                           "orthographic along the z axis, the direction of the cycle", v,
                           TruthKind::unknown});
    }
    return t;
}

} // namespace

CaseTruth family_truth(const std::string& family, const std::map<std::string, std::string>&,
                       uint64_t, const Mesh& mesh, int width, int height) {
    if (family == "sticks") return sticks_truth(mesh, width, height);
    return {};
}

TruthKind view_claim(const CaseTruth& t, int special) {
    if (special >= 0 && static_cast<std::size_t>(special) < t.views.size() &&
        t.views[static_cast<std::size_t>(special)].claim != TruthKind::unknown)
        return t.views[static_cast<std::size_t>(special)].claim;
    return t.kind == TruthKind::acyclic ? TruthKind::acyclic : TruthKind::unknown;
}

} // namespace vo::campaign
