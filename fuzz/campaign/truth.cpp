#include "campaign/truth.h"

#include "core/error.h"
#include "families/registry.h"
#include "families/sticks.h"

#if __has_include("families/views.h")
#include "families/views.h"
#define VISORDER_CAMPAIGN_EXACT_VIEWS 1
#endif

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

// The registry's ground truth (FamilyInfo::truth, families/truth.h) in the campaign's form.
// Written against the accessor's shape so that it compiles whether or not the registry has it
// yet: without it, only the fallback below knows anything.
template <typename Truth>
CaseTruth converted(const Truth& gt) {
    using Kind = decltype(gt.kind);
    CaseTruth t;
    t.kind = gt.kind == Kind::acyclic  ? TruthKind::acyclic
             : gt.kind == Kind::cyclic ? TruthKind::cyclic
                                       : TruthKind::unknown;
    t.reason = gt.reason;
    for (const auto& v : gt.cyclic_views)
        t.views.push_back({v.name, v.guarantee, v.view, TruthKind::cyclic});
    for (const auto& v : gt.acyclic_views)
        t.views.push_back({v.name, v.guarantee, v.view, TruthKind::acyclic});
    for (const auto& v : gt.notable_views)
        t.views.push_back({v.name, v.guarantee, v.view, TruthKind::unknown});
    return t;
}

template <typename Family>
bool registry_truth(const Family& f, const std::map<std::string, std::string>& params,
                    uint64_t seed, const Mesh& mesh, CaseTruth& out) {
    if constexpr (requires { f.truth; }) {
        if (!f.truth) return false;
        out = converted(f.truth(families::parse_params(f.name, f.params, params), seed, mesh));
        return true;
    } else {
        return false;
    }
}

// Before the registry states ground truth (branch families2), sticks is the one family with a
// known cycle (sticks.h: visible along -z and +z). Its directions are offered as special views,
// without the claim that a pixel ray runs through every crossing at this image size: the cycle
// checks then rest on the oracle's lists (no order consistent with them) alone.
CaseTruth sticks_fallback(const Mesh& mesh, int width, int height) {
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

// The families' generators of views with exact properties (families/views.h), when present.
void add_exact_views(const Mesh& mesh, uint64_t seed, int width, int height, CaseTruth& t) {
#ifdef VISORDER_CAMPAIGN_EXACT_VIEWS
    try {
        for (const auto& v : families::exact_views(mesh, seed, width, height))
            t.views.push_back({v.name, v.guarantee, v.view, TruthKind::unknown});
    } catch (const Error&) {
        // no exact view fits this mesh
    }
#else
    (void)mesh, (void)seed, (void)width, (void)height, (void)t;
#endif
}

} // namespace

CaseTruth family_truth(const std::string& family, const std::map<std::string, std::string>& params,
                       uint64_t seed, const Mesh& mesh, int width, int height) {
    CaseTruth t;
    const families::FamilyInfo* f = families::find_family(family);
    if (!f || !registry_truth(*f, params, seed, mesh, t)) {
        if (family == "sticks") t = sticks_fallback(mesh, width, height);
    }
    add_exact_views(mesh, seed, width, height, t);
    return t;
}

TruthKind view_claim(const CaseTruth& t, int special) {
    if (special >= 0 && static_cast<std::size_t>(special) < t.views.size() &&
        t.views[static_cast<std::size_t>(special)].claim != TruthKind::unknown)
        return t.views[static_cast<std::size_t>(special)].claim;
    return t.kind == TruthKind::acyclic ? TruthKind::acyclic : TruthKind::unknown;
}

} // namespace vo::campaign
