#include "stability/sweep_util.h"

#include "families/carved.h"

#include <cmath>
#include <cstdio>

namespace vo::stability {

Mesh carved_grid() {
    families::CarvedParams p;
    p.nx = p.ny = p.nz = 4, p.carve = 0.3, p.seed = 3;
    return families::make_carved(p);
}

std::string real_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

Mesh transformed(const Mesh& m, double scale, const Vec3& offset) {
    Mesh out = m;
    for (Vec3& p : out.points) p = p * scale + offset;
    return out;
}

View transformed(const View& v, double scale, const Vec3& offset) {
    View out = v;
    out.eye = v.eye * scale + offset;
    out.target = v.target * scale + offset;
    out.ortho_height = v.ortho_height * scale;
    return out;
}

double dyadic(double x, int k) {
    return std::ldexp(std::nearbyint(std::ldexp(x, k)), -k);
}

View dyadic_view(const Bounds3& box, Vec3 dir, int size, Projection p, double fovy_deg) {
    View v = framed_view(box, dir, size, size, p, fovy_deg);
    int e = 0;
    std::frexp(box.diagonal(), &e);
    const int k = 24 - e;
    for (int a = 0; a < 3; ++a)
        v.eye[a] = dyadic(v.eye[a], k), v.target[a] = dyadic(v.target[a], k);
    return v;
}

void run_views(const MeshRig& rig, const TransferFunction& tf, const std::string& sweep,
               const std::string& group, const std::vector<NamedCaseView>& views,
               const Options& opt, std::vector<OrderCase>& out, std::vector<ExactArtifacts>* keep) {
    for (const NamedCaseView& v : views) {
        CaseLabel label{sweep, group, v.name, v.param, v.expect_cyclic};
        ExactArtifacts art;
        out.push_back(run_order_case(rig, v.view, tf, label, opt, keep ? &art : nullptr));
        if (keep) keep->push_back(std::move(art));
    }
}

} // namespace vo::stability
